// The character format of a serial line (baud, data bits, parity, stop bits),
// and its flow control, shared by the termios serial port, the Modbus RTU
// transport and the config (which must not include termios for them).
#pragma once

#include <string>

namespace navd::drv {

enum class Parity { None, Even, Odd };
enum class FlowControl { None, RtsCts, XonXoff };

struct SerialLine {
  int baud = 9600;  // a standard rate: 300 .. 921600 (serial_line.cpp lists them)
  int data_bits = 8;  // 5 .. 8
  Parity parity = Parity::None;
  int stop_bits = 1;  // 1 or 2
};

/// True for the rates termios has a constant for, up to 921600.
bool is_standard_baud(int baud);
/// Throws std::invalid_argument naming `device` and the offending field.
void validate(const SerialLine& line, const std::string& device);
/// 'N', 'E' or 'O' (libmodbus's spelling).
char parity_char(Parity p);

}  // namespace navd::drv
