#include "io/imu_csv.h"

#include <stdexcept>

#include "io/csv_header.h"
#include "io/sample_rows.h"

namespace navd::io {
namespace {
const std::vector<std::string> kRate = {"gyro_x_radps",  "gyro_y_radps",  "gyro_z_radps",
                                        "accel_x_mps2", "accel_y_mps2", "accel_z_mps2"};
const std::vector<std::string> kIncrement = {"dtheta_x_rad", "dtheta_y_rad", "dtheta_z_rad",
                                             "dv_x_mps",     "dv_y_mps",     "dv_z_mps"};
const std::vector<std::string> kTemp = {"temp_ax_C", "temp_ay_C", "temp_az_C"};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

std::vector<std::string> imu_columns(bool increments, bool temperature) {
  auto cols = concat({"t_s"}, increments ? kIncrement : kRate);
  return temperature ? concat(cols, kTemp) : cols;
}

ReadResult<std::vector<ImuSample>> read_imu_csv(const std::string& path) {
  TextFile file(path);
  const CsvHeader header = CsvHeader::read(file);
  const bool rate = header.find(kRate[0]).has_value();
  const bool increment = header.find(kIncrement[0]).has_value();
  if (rate == increment) {
    throw FormatError(path, 0, rate ? kIncrement[0] : kRate[0],
                      rate ? "rate and increment columns mixed"
                           : "neither rate (gyro_x_radps, ...) nor increment (dtheta_x_rad, ...) "
                             "columns");
  }
  const auto data = header.require(concat({"t_s"}, increment ? kIncrement : kRate));
  const auto temp = header.optional_group(kTemp);
  header.reject_unknown(imu_columns(increment, true));
  detail::ImuLayout layout{data[0], {data[1], data[2], data[3]}, {data[4], data[5], data[6]},
                           std::nullopt, increment};
  if (!temp.empty()) layout.temp = detail::Index3{temp[0], temp[1], temp[2]};
  return detail::read_rows<ImuSample>(file, split_csv, header.names(), layout);
}

ImuCsvWriter::ImuCsvWriter(std::string path, bool increments, bool temperature,
                           const std::string& comment)
    : out_(std::move(path), column_specs(imu_columns(increments, temperature)), comment),
      increments_(increments),
      temperature_(temperature) {}

void ImuCsvWriter::write(const ImuSample& s) {
  if (s.increments != increments_ || s.has_temperature != temperature_) {
    throw std::invalid_argument(out_.path() + ": IMU sample of another kind than the file");
  }
  const double row[10] = {ns_to_s(s.t_ns),  s.w_ib_b_radps.x(), s.w_ib_b_radps.y(),
                          s.w_ib_b_radps.z(), s.f_b_mps2.x(),   s.f_b_mps2.y(),
                          s.f_b_mps2.z(),   s.temp_a_C.x(),     s.temp_a_C.y(),
                          s.temp_a_C.z()};
  out_.write_row(row);
}

void write_imu_csv(const std::string& path, const std::vector<ImuSample>& samples,
                   const std::string& comment) {
  if (samples.empty()) throw std::invalid_argument(path + ": no IMU samples to write");
  ImuCsvWriter w(path, samples.front().increments, samples.front().has_temperature, comment);
  for (const auto& s : samples) w.write(s);
  w.close();
}

}  // namespace navd::io
