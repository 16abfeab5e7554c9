// The [imu.device], [gps.device] and [mag.device] sections of the schema
// (docs/config.md): the devices' links and their decoders' settings. Part of
// visit_schema (config_schema.h); internal to navconfig.
#pragma once

#include <array>

#include "config/devices.h"
#include "config/schema_types.h"

namespace navd::config_detail {

constexpr std::array<Choice<LinkKind>, 5> kLinkKind{{{"none", LinkKind::None},
                                                     {"serial", LinkKind::Serial},
                                                     {"modbus_rtu", LinkKind::ModbusRtu},
                                                     {"modbus_tcp", LinkKind::ModbusTcp},
                                                     {"can", LinkKind::Can}}};
constexpr std::array<Choice<drv::Parity>, 3> kParity{
    {{"none", drv::Parity::None}, {"even", drv::Parity::Even}, {"odd", drv::Parity::Odd}}};
constexpr std::array<Choice<drv::FlowControl>, 3> kFlow{{{"none", drv::FlowControl::None},
                                                         {"rtscts", drv::FlowControl::RtsCts},
                                                         {"xonxoff", drv::FlowControl::XonXoff}}};
constexpr std::array<Choice<drv::CalibrationModel>, 2> kCalModel{
    {{"paper", drv::CalibrationModel::Paper},
     {"manufacturer", drv::CalibrationModel::Manufacturer}}};
constexpr std::array<Choice<drv::gps::GpsProtocol>, 4> kGpsProtocol{
    {{"auto", drv::gps::GpsProtocol::Auto},
     {"nmea", drv::gps::GpsProtocol::Nmea},
     {"ubx", drv::gps::GpsProtocol::Ubx},
     {"novatel", drv::gps::GpsProtocol::Novatel}}};
constexpr std::array<Choice<GpsFix>, 10> kGpsFix{{{"none", GpsFix::None},
                                                 {"time_only", GpsFix::TimeOnly},
                                                 {"manual", GpsFix::Manual},
                                                 {"unverified", GpsFix::Unverified},
                                                 {"dead_reckoning", GpsFix::DeadReckoning},
                                                 {"simulator", GpsFix::Simulator},
                                                 {"single", GpsFix::Single},
                                                 {"differential", GpsFix::Differential},
                                                 {"rtk_fixed", GpsFix::RtkFixed},
                                                 {"rtk_float", GpsFix::RtkFloat}}};
constexpr std::array<Choice<drv::MagTransport>, 3> kMagFrames{
    {{"serial", drv::MagTransport::Serial},
     {"modbus", drv::MagTransport::Modbus},
     {"can", drv::MagTransport::Can}}};
constexpr std::array<Choice<drv::MagAdcCoding>, 2> kMagCoding{
    {{"twos_complement", drv::MagAdcCoding::TwosComplement},
     {"offset_binary", drv::MagAdcCoding::OffsetBinary}}};

constexpr int kMaxStream = 65535;

// The keys of a link, the same for every device.
template <class V, class Link>
void visit_link(V& v, Link& l) {
  v.choice("link", l.kind, kLinkKind, "none, serial, modbus_rtu, modbus_tcp or can");
  v.text("path", l.path, "serial and modbus_rtu: the tty");
  v.integer("baud", l.line.baud, 50, 4000000, "serial and modbus_rtu");
  v.integer("data_bits", l.line.data_bits, 5, 8, "serial and modbus_rtu");
  v.choice("parity", l.line.parity, kParity, "none, even or odd");
  v.integer("stop_bits", l.line.stop_bits, 1, 2, "serial and modbus_rtu");
  v.choice("flow_control", l.flow, kFlow, "serial: none, rtscts or xonxoff");
  v.text("host", l.host, "modbus_tcp: IPv4 address");
  v.integer("port", l.port, 1, 65535, "modbus_tcp");
  v.integer("unit", l.unit, 0, 255, "Modbus unit (slave) id");
  v.number("response_timeout_s", l.response_timeout_s, kSI, Range::Positive, "Modbus reply timeout");
  v.number("poll_rate_hz", l.poll_rate_hz, kSI, Range::Positive, "Modbus reads per second");
  v.text("interface", l.interface, "can: the SocketCAN interface");
}

template <class V, class Edge, class Stream>
void visit_edge_line(V& v, Edge& e, Stream& stream) {
  v.flag("enabled", e.enabled, "record and use this line's edges");
  v.text("chip", e.chip, "gpiochip name, path, label or number");
  v.integer("line", e.line, 0, 1023, "line offset on the chip");
  v.integer("stream", stream, 0, kMaxStream, "navlog stream id of its edges");
}

template <class V, class Config>
void visit_devices(V& v, Config& c) {
  auto& d = c.devices;
  auto& imu = d.imu;
  v.section("imu.device", "the IMU's ADC card (docs/drivers_imu.md)");
  visit_link(v, d.imu_link);
  v.integer("stream", imu.card_stream, 0, kMaxStream, "navlog stream id of the card's records");
  v.integer("can_base_id", imu.can_base_id, 0, 0x7ff, "can: id of a scan's first frame");
  v.text("calibration_file", d.imu_calibration_file,
         "docs/calibration.md; relative to this file's folder; empty: none");
  v.choice("calibration_model", imu.model, kCalModel, "paper (equations 2, 3) or manufacturer");
  v.flag("strict_device_id", imu.strict_device_id,
         "refuse a card whose serial is not the calibration's");
  v.number("scan_rate_hz", imu.scan_rate_hz, kSI, Range::Positive, "scans per second");
  v.number("full_scale_V", imu.full_scale_V, kSI, Range::Positive, "converter: +-full scale");
  v.number("channel_period_s", imu.channel_period_s, kSI, Range::NonNegative,
           "multiplexer: time between channels");
  v.number("scan_start_offset_s", imu.scan_start_offset_s, kSI, Range::NonNegative,
           "first conversion after the scan start");
  v.integer("ring_size", imu.ring_size, 1, 7, "scans the card buffers (K)");
  v.number("read_latency_s", imu.read_latency_s, kSI, Range::NonNegative,
           "least delay from a scan to its record's arrival");
  v.number("clock_leak_ppm", imu.clock_leak_ppm, kSI, Range::NonNegative,
           "card clock drift the timing model follows");
  v.int_list("gyro_channel", imu.gyro_channel, 0, 15, "ADC channels of x, y, z");
  v.int_list("accel_channel", imu.accel_channel, 0, 15, "ADC channels of x, y, z");
  v.int_list("accel_temp_channel", imu.accel_temp_channel, -1, 15, "-1: not connected");
  v.int_list("gyro_temp_channel", imu.gyro_temp_channel, -1, 15, "-1: not connected");
  v.int_list("scan_order", imu.scan_order, 0, 15, "the multiplexer's conversion order");

  v.section("imu.device.data_ready", "the card's scan-start line");
  visit_edge_line(v, d.imu_data_ready, imu.data_ready_stream);

  auto& gps = d.gps;
  v.section("gps.device", "the GPS receiver (docs/gps.md)");
  visit_link(v, d.gps_link);
  v.integer("stream", gps.gps_stream, 0, kMaxStream, "navlog stream id of its bytes");
  v.choice("protocol", gps.protocol, kGpsProtocol, "auto, nmea, ubx or novatel");
  v.integer("leap_seconds", gps.leap_seconds, 0, 100, "GPS - UTC until the receiver says");
  v.number("latency_s", gps.latency_s, kSI, Range::NonNegative,
           "least delay from time of validity to arrival (without PPS)");
  v.integer("clock_window", gps.clock_window, 1, 256, "epochs of the latency min filter");
  v.number("default_sigma_h_m", gps.default_sigma_h_m, kSI, Range::Positive,
           "when the protocol gives no accuracy");
  v.number("default_sigma_up_m", gps.default_sigma_up_m, kSI, Range::Positive, "the same, up");
  v.number("default_sigma_v_mps", gps.default_sigma_v_mps, kSI, Range::Positive,
           "the same, velocity");
  v.choice("min_fix", gps.min_fix, kGpsFix, "epochs below this are counted, not used");
  v.int_list("hunt_bauds", gps.hunt_bauds, 50, 4000000, "tried in turn while nothing decodes at baud");
  v.flag("setup", gps.setup, "configure the receiver at start");
  v.number("rate_hz", gps.rate_hz, kSI, Range::Positive, "setup: measurement rate");
  v.integer("ubx_port", gps.ubx_port, 0, 4, "setup: u-blox port id");
  v.text("novatel_port", gps.novatel_port, "setup: NovAtel port name");

  v.section("gps.device.pps", "the receiver's pulse-per-second line");
  visit_edge_line(v, d.gps_pps, gps.pps_stream);
  v.flag("rising", gps.pps_rising, "the rising edge is the top of the second");

  auto& mag = d.mag;
  v.section("mag.device", "the fluxgate magnetometer (docs/drivers_mag.md)");
  visit_link(v, d.mag_link);
  v.choice("frames", mag.transport, kMagFrames, "what its records hold: serial, modbus or can");
  v.integer("stream", mag.stream, 0, kMaxStream, "navlog stream id of its records");
  v.seconds_ns("latency_s", mag.latency_ns, "measurement instant to its frame's reference event");
  v.number("range_nT", mag.range_nT, kSI, Range::Positive, "serial, can: saturation level");

  v.section("mag.device.modbus", "the ADC module, when frames is \"modbus\"");
  v.integer("first_register", mag.modbus.first_register, 0, 65535, "the X channel");
  v.integer("channels", mag.modbus.channels, 3, 4, "3: X Y Z; 4: and temperature");
  v.choice("coding", mag.modbus.coding, kMagCoding, "twos_complement or offset_binary");
  v.number("full_scale_V", mag.modbus.full_scale_V, kSI, Range::Positive, "converter: +-full scale");
  v.vec3("scale_nT_per_V", mag.modbus.scale_nT_per_V, "per axis, the sensor's data sheet");
  v.vec3("offset_nT", mag.modbus.offset_nT, "per axis");
  v.number("temperature_C_per_V", mag.modbus.temperature_C_per_V, kSI, Range::Any,
           "channels = 4: degC = this * volts + temperature_offset_C");
  v.number("temperature_offset_C", mag.modbus.temperature_offset_C, kSI, Range::Any, "channels = 4");

  v.section("mag.device.can", "the CAN frames, when frames is \"can\"");
  v.integer("base_id", mag.can.base_id, 0, 0x1fffffff, "id of the first frame");
  v.flag("extended", mag.can.extended, "29-bit ids");
}

}  // namespace navd::config_detail
