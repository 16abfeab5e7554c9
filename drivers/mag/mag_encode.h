// The inverse of the fluxgate decoders, for the simulator and the tests: a
// field in the magnetometer's axes (nT) to what the sensor puts on its
// transport. Each output is exact at the format's resolution: ASCII 0.01 nT
// (decoded within 0.005 nT), CAN 0.02 nT (within 0.01 nT), Modbus one count
// (within half a count, scale_nT_per_V * full_scale_V / 65536 per axis: 1.53 nT
// for the default +-10 V and 10000 nT/V). Values beyond a format's range are clipped to
// it, as the sensor's output would be.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "drivers/mag/mag_config.h"

namespace navd::drv {

/// The $MAGXYZ frame with counter `seq`, X Y Z to 0.01 nT and the temperature
/// to 0.01 degC (NaN: empty field), "\r\n" included; `out` is cleared first.
void encode_mag_ascii(const Eigen::Vector3d& B_m_nT, std::uint16_t seq, double temp_C,
                      std::vector<std::uint8_t>& out);

/// The module's register values for B_m_nT, X Y Z then (4 channels) the
/// temperature channel at temp_V volts: the inverse of the configured scaling.
std::array<std::uint16_t, 4> mag_registers(const MagModbusLayout& l, const Eigen::Vector3d& B_m_nT,
                                           double temp_V = 0.0);
/// The ModbusRegisters record payload (raw_record.h) of one poll's reply.
void encode_mag_modbus(const MagModbusLayout& l, const Eigen::Vector3d& B_m_nT,
                       std::vector<std::uint8_t>& out, double temp_V = 0.0);

/// The CanFrame record payloads (raw_record.h) of frames base_id + 0 and + 1;
/// the status over-range bit is set when a component is at or beyond range_nT.
void encode_mag_can(const MagCanLayout& l, const Eigen::Vector3d& B_m_nT, std::uint16_t seq,
                    double temp_C, double range_nT, std::array<std::vector<std::uint8_t>, 2>& out);

}  // namespace navd::drv
