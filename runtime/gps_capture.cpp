#include "runtime/gps_capture.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "drivers/gps/gps_decoder.h"
#include "drivers/gps/gps_epoch_decoder.h"

namespace navd::runtime {
namespace {

class Collect : public drv::gps::EpochSink {
 public:
  Collect(const drv::gps::GpsDecoderConfig& c, GpsCapture& out) : c_(c), out_(out) {}
  void epoch(const drv::gps::GpsEpoch& e) override {
    ++epochs;
    if (!e.h_m) {
      ++no_height;
      return;
    }
    if (drv::gps::fix_rank(e.fix) < drv::gps::fix_rank(c_.min_fix)) {
      ++below_min_fix;
      return;
    }
    if (!out_.samples.empty() && e.gps_ns <= out_.samples.back().t_ns) {
      ++out_of_order;
      return;
    }
    GpsSample s = drv::gps::to_gps_sample(e, e.gps_ns, c_);
    s.t_rx_ns = s.t_ns;
    out_.samples.push_back(s);
  }
  std::size_t epochs = 0, no_height = 0, below_min_fix = 0, out_of_order = 0;

 private:
  const drv::gps::GpsDecoderConfig& c_;
  GpsCapture& out_;
};

}  // namespace

GpsCapture read_gps_capture(const std::string& path, const drv::gps::GpsDecoderConfig& c) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  GpsCapture out;
  Collect sink(c, out);
  drv::gps::GpsEpochDecoder dec(c.protocol, c.leap_seconds);
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    dec.feed(reinterpret_cast<const std::uint8_t*>(buf), static_cast<std::size_t>(in.gcount()), 0, sink);
  if (in.bad()) throw std::runtime_error(path + ": read error: " + std::strerror(errno));
  dec.finish(0, sink);
  out.summary = path + ": " + std::to_string(out.samples.size()) + " GPS epochs of " +
                std::to_string(sink.epochs) + " decoded (" + std::to_string(sink.no_height) +
                " without an ellipsoidal height, " + std::to_string(sink.below_min_fix) +
                " below the minimum fix, " + std::to_string(sink.out_of_order) + " out of order)";
  return out;
}

}  // namespace navd::runtime
