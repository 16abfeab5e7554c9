// Writes the seed corpora of the fuzz targets (tests/fuzz/corpus/<target>/)
// from navd's own encoders, writers and test captures, each input prefixed
// with the option bytes its target reads first (see each <target>_fuzz.cpp).
// Usage: fuzz_make_seeds SOURCE_DIR OUT_DIR. Small on purpose: the fuzzer
// grows its own corpus; these only start it inside every format.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/gps/gps_encode.h"
#include "drivers/imu/adc_imu_encoder.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/mag/mag_encode.h"
#include "drivers/navlog/navlog_format.h"
#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/mag_csv.h"
#include "io/nav_csv.h"
#include "tests/fuzz/fuzz_records.h"
#include "tests/imu/imu_fixtures.h"

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

fs::path g_out;
fs::path g_src;

void put(const std::string& target, const std::string& name, const Bytes& prefix, const Bytes& body) {
  fs::create_directories(g_out / target);
  std::ofstream f(g_out / target / name, std::ios::binary);
  f.write(reinterpret_cast<const char*>(prefix.data()), static_cast<std::streamsize>(prefix.size()));
  f.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
}

Bytes head_of(const fs::path& p, std::size_t n) {
  std::ifstream in(p, std::ios::binary);
  Bytes b{std::istreambuf_iterator<char>(in), {}};
  if (b.size() > n) b.resize(n);
  return b;
}

Bytes text(const std::string& s) { return {s.begin(), s.end()}; }

struct Collect : navd::drv::RecordSink {
  Bytes bytes;
  std::int64_t t = navd::fuzz::kFirstRecordNs;
  std::vector<navd::fuzz::Record> kept;
  void record(const navd::drv::RawRecord& r) override {
    if (bytes.empty()) t = r.t_ns;
    t = navd::fuzz::append_record(r, t, bytes);
    kept.push_back({r.stream, r.kind, r.t_ns, {r.data, r.data + r.size}});
  }
};

void gps_seeds() {
  const fs::path data = g_src / "tests/data/gps";
  for (const char* f : {"corpus/false_headers.ubx", "corpus/cr_cr_lf.nmea", "corpus/ubx_to_nmea.bin",
                        "corpus/fix_classes.nmea", "corpus/hnr_between_pvt.ubx", "mixed.bin",
                        "novatel_bestxyzb.gps", "nmea_survey.nmea", "ubx_navpvt.ubx"}) {
    const Bytes b = head_of(data / f, 2048);
    const std::string name = fs::path(f).filename().string();
    put("gps_lexer", name, {0, 5}, b);
    put("gps_decoder", name, {0, 10}, b);
  }
  // A piece of a real u-blox capture (BSD 3-Clause, walk_0827.LICENSE here).
  const Bytes real = head_of(data / "corpus/walk_0827_excerpt.ubx", 3072);
  put("gps_lexer", "walk_0827_excerpt.ubx", {2, 7}, real);
  put("gps_decoder", "walk_0827_excerpt.ubx", {2, 10}, real);
}

void adc_seeds() {
  const navd::drv::ImuCalibration cal = navd::test::test_calibration();
  const auto truth = navd::test::motion(12, 200.0, navd::fuzz::kFirstRecordNs);
  for (int variant = 0; variant < 3; ++variant) {
    navd::drv::AdcImuConfig c;
    navd::drv::AdcEncoderOptions o;
    c.ring_size = 7;
    if (variant == 1) o.scans_per_read = 3;
    if (variant == 2) o.transport = navd::drv::AdcEncoderOptions::Transport::Can;
    navd::drv::AdcImuEncoder enc(c, cal, o);
    Collect out;
    for (const auto& s : truth) enc.push(s, out);
    enc.finish(out);
    const char* names[] = {"modbus_ring", "modbus_3_per_read", "can"};
    put("adc_imu", names[variant], {static_cast<std::uint8_t>((c.ring_size - 1) << 3)}, out.bytes);
    if (variant == 0) {
      put("navlog_roundtrip", "adc_records", {0xFF, 0xFF, 0, 0, 0}, out.bytes);
      put("navlog_roundtrip", "adc_records_cut", {0x40, 0x01, 0x30, 0, 0x5A}, out.bytes);
      navd::drv::navlog::Header h;
      h.creator = "fuzz_make_seeds";
      h.config_toml = "[imu]\nrate_hz = 200\n";
      h.calibration_toml = "serial = 1\n";
      Bytes file;
      navd::drv::navlog::encode_header(h, file);
      for (const auto& r : out.kept) {
        const std::size_t at = file.size();
        file.resize(at + navd::drv::navlog::encoded_size(r.view()));
        navd::drv::navlog::encode_record(r.view(), file.data() + at);
      }
      put("navlog_reader", "adc.navlog", {}, file);
      file.resize(file.size() - 7);  // a torn tail
      put("navlog_reader", "adc_torn.navlog", {}, file);
    }
  }
  put("navlog_reader", "sim_van_nmea_head.navlog", {},
      head_of(g_src / "tests/data/gps/corpus/sim_van_nmea.navlog", 3000));
}

void mag_seeds() {
  navd::drv::MagDecoderConfig c;
  Collect serial, modbus, can;
  Bytes b;
  std::array<Bytes, 2> frames;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d B(20000.0 + 10 * k, -3000.0, 45000.0 - 5 * k);
    const std::int64_t t = navd::fuzz::kFirstRecordNs + k * 50'000'000LL;
    navd::drv::encode_mag_ascii(B, static_cast<std::uint16_t>(k), 21.5, b);
    serial.record({c.stream, navd::drv::RecordKind::SerialBytes, t, b.data(), b.size()});
    navd::drv::encode_mag_modbus(c.modbus, B, b);
    modbus.record({c.stream, navd::drv::RecordKind::ModbusRegisters, t, b.data(), b.size()});
    navd::drv::encode_mag_can(c.can, B, static_cast<std::uint16_t>(k), 21.5, c.range_nT, frames);
    for (const Bytes& f : frames)
      can.record({c.stream, navd::drv::RecordKind::CanFrame, t, f.data(), f.size()});
  }
  put("mag", "serial", {0}, serial.bytes);
  put("mag", "modbus", {1}, modbus.bytes);
  put("mag", "can", {2}, can.bytes);
}

void file_seeds() {
  put("config", "navd.toml", {}, head_of(g_src / "config/navd.toml", 1 << 16));
  std::ostringstream cal;
  navd::drv::write_calibration(navd::test::test_calibration(), cal);
  put("calibration", "test_card.cal.toml", {}, text(cal.str()));

  const fs::path tmp = fs::temp_directory_path() / "navd_fuzz_seeds.csv";
  const auto imu = navd::test::motion(8, 100.0, 0);
  navd::io::write_imu_csv(tmp, imu, "seed");
  put("csv", "imu.csv", {0}, head_of(tmp, 1 << 16));
  std::vector<navd::GpsSample> gps(4);
  std::vector<navd::MagSample> mag(4);
  for (int k = 0; k < 4; ++k) {
    gps[k].t_ns = mag[k].t_ns = k * 100'000'000LL;
    gps[k].lat_rad = 0.7 + 1e-7 * k;
    gps[k].lon_rad = -1.8;
    gps[k].h_m = 1600.0;
    mag[k].B_m_nT << 20000.0, -3000.0, 45000.0;
  }
  navd::io::write_gps_csv(tmp, gps, "seed");
  put("csv", "gps.csv", {1}, head_of(tmp, 1 << 16));
  navd::io::write_mag_csv(tmp, mag, "seed");
  put("csv", "mag.csv", {2}, head_of(tmp, 1 << 16));
  navd::io::NavTable nav(navd::io::nav_columns());
  for (int k = 0; k < 3; ++k) {
    std::vector<double> row(nav.cols(), 0.0);
    row[0] = 0.1 * k;
    nav.add_row(row);
  }
  navd::io::write_table_csv(tmp, nav, "seed");
  put("csv", "truth.csv", {3}, head_of(tmp, 1 << 16));
  put("csv", "truth_sensors.csv", {4}, head_of(tmp, 1 << 16));
  fs::remove(tmp);

  // The KF-GINS dataset layouts (io/kf_gins.h). corpus/importers/walk_0827.pos,
  // lines of a real RTKLIB solution (BSD 3-Clause, walk_0827.LICENSE), is
  // committed as copied, not written here.
  put("importers", "kf_gins.imu", {0},
      text("# t dtheta dvel\n456300.000 1.2e-5 -3.0e-6 2.0e-6 1.0e-3 -2.0e-4 -9.8e-2\n"
           "456300.005 1.1e-5 -3.1e-6 2.1e-6 1.1e-3 -2.1e-4 -9.8e-2\n"));
  put("importers", "kf_gins.gnss", {1},
      text("456300.000 30.4447873 114.4718365 20.899 0.005 0.004 0.008\n"
           "456301.000 30.4447874 114.4718366 20.901 0.005 0.004 0.008\n"));
  put("importers", "kf_gins.nav", {2},
      text("2017 456300.000 30.4447873 114.4718365 20.899 0.001 -0.002 0.0003 0.85 -2.04 185.7\n"
           "2017 456300.005 30.4447873 114.4718365 20.899 0.001 -0.002 0.0003 0.85 -2.04 185.7\n"));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  g_src = argv[1];
  g_out = argv[2];
  gps_seeds();
  adc_seeds();
  mag_seeds();
  file_seeds();
  return 0;
}
