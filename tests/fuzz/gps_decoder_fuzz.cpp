// The GPS decoder (drivers/gps/gps_decoder.h: lexer, NMEA/UBX/NovAtel
// parsers, epoch assembler, clock) on any receiver bytes, with PPS edges.
// Invariants on every reading handed on: finite position, velocity and
// sigmas, latitude within +-90 deg and longitude within +-180 deg, sigmas not
// negative, the payload's time equal to the meta's, sequence numbers
// consecutive from 0, a fix class the decoder's minimum admits.
// Input: u8 protocol (% 4: auto, NMEA, UBX, NovAtel), u8 PPS period (in
// reads, 0: none), then the bytes, read 64 at a time 10 ms apart.
#include <cmath>

#include "drivers/gps/gps_decoder.h"
#include "tests/fuzz/fuzz_records.h"

namespace {

namespace gps = navd::drv::gps;

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

struct Check : navd::drv::SampleSink {
  std::uint64_t seq = 0;
  void gps(const navd::drv::GpsReading& r) override {
    const navd::GpsSample& s = r.payload;
    FUZZ_CHECK(r.meta.seq == seq++);
    FUZZ_CHECK(s.t_ns == r.meta.t_valid_ns);
    FUZZ_CHECK(std::isfinite(s.lat_rad) && std::abs(s.lat_rad) <= M_PI / 2);
    FUZZ_CHECK(std::isfinite(s.lon_rad) && std::abs(s.lon_rad) <= M_PI);
    FUZZ_CHECK(std::isfinite(s.h_m));
    FUZZ_CHECK(finite(s.v_n_mps) && finite(s.sigma_r_n_m) && std::isfinite(s.sigma_v_mps));
    FUZZ_CHECK(s.sigma_r_n_m.minCoeff() >= 0.0 && s.sigma_v_mps >= 0.0);
    FUZZ_CHECK(gps::fix_rank(s.fix) >= gps::fix_rank(navd::GpsFix::Single));
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  navd::fuzz::Input in(data, size);
  gps::GpsDecoderConfig c;
  c.protocol = static_cast<gps::GpsProtocol>(in.u8() % 4);
  const int pps_every = in.u8();
  gps::GpsDecoder dec(c);
  Check check;
  std::int64_t t = navd::fuzz::kFirstRecordNs;
  const std::uint8_t edge[] = {0, 0, 0, 0, 1};  // line 0, rising
  for (int k = 1; in.left() > 0; ++k, t += 10'000'000) {
    std::size_t got = 0;
    const std::uint8_t* p = in.take(64, got);
    dec.feed({c.gps_stream, navd::drv::RecordKind::SerialBytes, t, p, got}, check);
    if (pps_every && k % pps_every == 0)
      dec.feed({c.pps_stream, navd::drv::RecordKind::GpioEdge, t + 1, edge, sizeof edge}, check);
  }
  return 0;
}
