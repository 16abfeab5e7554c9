// Fast decimal formatting of doubles for the CSV writer. std::to_chars with
// a precision is exact but costs ~50 ns a number, which makes writing a
// solution file of 120 000 rows x 30 columns take a noticeable fraction of a
// second; these round the scaled value to an integer and print its digits,
// ~4x faster. The result may differ from the correctly rounded decimal in the
// last digit when the value lies within a few ulp of a rounding tie; the
// error stays below 0.5 units of the last digit plus a few ulp of the value.
// Values outside the fast range fall back to std::to_chars.
#pragma once

namespace navd::io {

/// Longest output of the functions below, and the buffer size they need: they
/// may write scratch bytes past the end they return, within this size.
constexpr int kMaxNumberChars = 340;

/// v in fixed notation with `decimals` (0..17) digits after the point, like
/// printf("%.*f"); returns the end of the text.
char* format_fixed(char* out, double v, int decimals);

/// v with `digits` (1..15) significant digits like printf("%.*g"): fixed
/// notation for exponents -5 < e < digits, else d.ddde[+-]XX; trailing zeros
/// are dropped. Returns the end of the text.
char* format_general(char* out, double v, int digits);

}  // namespace navd::io
