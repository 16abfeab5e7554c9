#include "drivers/serial_line.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace navd::drv {
namespace {

constexpr int kStandardBauds[] = {300,    600,    1200,   2400,   4800,   9600,   19200,
                                  38400,  57600,  115200, 230400, 460800, 500000, 576000,
                                  921600};

}  // namespace

bool is_standard_baud(int baud) {
  return std::find(std::begin(kStandardBauds), std::end(kStandardBauds), baud) !=
         std::end(kStandardBauds);
}

void validate(const SerialLine& line, const std::string& device) {
  const std::string where = "serial line " + device + ": ";
  if (!is_standard_baud(line.baud))
    throw std::invalid_argument(where + "baud " + std::to_string(line.baud) +
                                " is not a standard rate (300 .. 921600)");
  if (line.data_bits < 5 || line.data_bits > 8)
    throw std::invalid_argument(where + "data_bits must be 5 .. 8, got " +
                                std::to_string(line.data_bits));
  if (line.stop_bits != 1 && line.stop_bits != 2)
    throw std::invalid_argument(where + "stop_bits must be 1 or 2, got " +
                                std::to_string(line.stop_bits));
}

char parity_char(Parity p) {
  switch (p) {
    case Parity::None: return 'N';
    case Parity::Even: return 'E';
    case Parity::Odd: return 'O';
  }
  return 'N';
}

}  // namespace navd::drv
