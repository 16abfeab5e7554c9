#include "tools/mon/mon_view.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace navd::mon {
namespace {

using nlohmann::json;

// A member as text: numbers with `decimals` digits after the point (negative:
// that many significant digits, for values of any scale), strings and booleans as they
// are, "-" where the member is missing or null (unknown).
std::string field(const json& o, const char* key, int decimals = 3) {
  if (!o.is_object()) return "-";
  const auto it = o.find(key);
  if (it == o.end() || it->is_null()) return "-";
  if (it->is_boolean()) return it->get<bool>() ? "yes" : "no";
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return std::to_string(it->get<long long>());
  if (it->is_number()) {
    char b[64];
    if (decimals >= 0) std::snprintf(b, sizeof b, "%.*f", decimals, it->get<double>());
    else std::snprintf(b, sizeof b, "%.*g", -decimals, it->get<double>());
    return b;
  }
  return it->dump();
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}

std::string left(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

class Lines {
 public:
  explicit Lines(int width) : width_(static_cast<std::size_t>(width)) {}
  void add(const std::string& l) { out_ += (l.size() > width_ ? l.substr(0, width_) : l) + "\n"; }
  // "title item item ...", continued on lines indented under the first item
  // rather than cut at the width.
  void add_wrapped(const std::string& title, const std::vector<std::string>& items) {
    std::string l = title;
    for (const std::string& it : items) {
      if (l.size() > title.size() && l.size() + 1 + it.size() > width_) {
        add(l);
        l = std::string(title.size(), ' ');
      }
      l += " " + it;
    }
    add(l);
  }
  std::string str() const { return out_; }

 private:
  std::size_t width_;
  std::string out_;
};

void nav_lines(Lines& L, const json& n) {
  L.add("Time      " + field(n, "time") + "   GPS week " + field(n, "gps_week") + "  tow " +
        field(n, "gps_tow_s") + " s");
  L.add("Mode      " + field(n, "navd_mode") + "   (gpsd mode " + field(n, "mode") + ", status " +
        field(n, "status") + ")");
  L.add("Latitude  " + pad(field(n, "lat", 9), 15) + " deg     sigma N " +
        pad(field(n, "sigma_n_m"), 9) + " m");
  L.add("Longitude " + pad(field(n, "lon", 9), 15) + " deg     sigma E " +
        pad(field(n, "sigma_e_m"), 9) + " m");
  L.add("Height    " + pad(field(n, "altHAE"), 15) + " m HAE   sigma D " +
        pad(field(n, "sigma_d_m"), 9) + " m");
  L.add("Vel N/E/D " + pad(field(n, "velN"), 9) + pad(field(n, "velE"), 9) + pad(field(n, "velD"), 9) +
        " m/s  sigma " + field(n, "sigma_vn_mps") + " " + field(n, "sigma_ve_mps") + " " +
        field(n, "sigma_vd_mps"));
  L.add("Speed     " + pad(field(n, "speed"), 9) + " m/s  Track " + pad(field(n, "track", 2), 7) +
        " deg  Climb " + field(n, "climb") + " m/s");
  L.add("Roll      " + pad(field(n, "roll"), 9) + " deg  sigma " + field(n, "sigma_roll_deg") + " deg");
  L.add("Pitch     " + pad(field(n, "pitch"), 9) + " deg  sigma " + field(n, "sigma_pitch_deg") +
        " deg");
  L.add("Heading   " + pad(field(n, "heading"), 9) + " deg  sigma " +
        field(n, "sigma_heading_deg") + " deg");
}

// "k1 n1", "k2 n2", ...: one of the filter's per-measurement-type tables.
std::vector<std::string> per_type(const json& filter, const char* key) {
  std::vector<std::string> items;
  const json counts = filter.value(key, json::object());
  for (const auto& [k, v] : counts.items()) items.push_back(k + " " + v.dump());
  return items;
}

void status_lines(Lines& L, const json& s) {
  L.add("Sensors   name          rate_hz    age_s  errors  stale  reconnects  temp_C");
  for (const json& e : s.value("sensors", json::array()))
    L.add("          " + left(field(e, "name"), 12) + pad(field(e, "rate_hz", 1), 9) +
          pad(field(e, "age_s"), 9) + pad(field(e, "decode_errors"), 8) + pad(field(e, "stale"), 7) +
          pad(field(e, "reconnects"), 12) + pad(field(e, "temperature_C", 1), 8));
  L.add("Queues    name          capacity  high_water  drops");
  for (const json& q : s.value("queues", json::array()))
    L.add("          " + left(field(q, "name"), 12) + pad(field(q, "capacity"), 10) +
          pad(field(q, "high_water"), 12) + pad(field(q, "drops"), 7));
  const json f = s.value("filter", json::object());
  L.add_wrapped("Fused    ", per_type(f, "fused"));
  L.add_wrapped("Rejected ", per_type(f, "rejected"));
  L.add_wrapped("Faults   ", {"imu gaps " + field(f, "imu_gaps") + " rejected " + field(f, "imu_rejected"),
                              "imu temp invalid " + field(f, "imu_temp_invalid"),
                              "gps invalid " + field(f, "gps_invalid") + " late " + field(f, "gps_late") +
                                  " dropped " + field(f, "gps_dropped") + " resets " + field(f, "gps_resets"),
                              "mag late " + field(f, "mag_late") + " dropped " + field(f, "mag_dropped"),
                              "numerical " + field(f, "numerical_faults")});
  L.add("Filter    updates " + field(f, "updates") + "  iterations " + field(f, "iterations"));
  std::vector<std::string> errors;
  for (const json& e : s.value("sensor_errors", json::array()))
    errors.push_back(field(e, "name") + " " + field(e, "value", -4) + "+-" + field(e, "sigma", -2));
  L.add_wrapped("Errors   ", errors);
  const json r = s.value("recorder", json::object());
  L.add("Recorder  " + field(r, "state") + " " + field(r, "file") + "  bytes " + field(r, "bytes") +
        "  dropped " + field(r, "drops") + "  rotations " + field(r, "rotations"));
  const json d = s.value("daemon", json::object());
  L.add("Daemon    cpu " + field(d, "cpu_percent", 2) + " %  latency p50 " +
        field(d, "latency_p50_ms") + " p99 " + field(d, "latency_p99_ms") + " ms  jitter p99 " +
        field(d, "tick_jitter_p99_ms") + " ms  uptime " + field(d, "uptime_s", 0) + " s");
}

long long sum_of(const json& s, const char* array, const char* key) {
  long long n = 0;
  for (const json& e : s.value(array, json::array()))
    if (e.contains(key) && e[key].is_number_integer()) n += e[key].get<long long>();
  return n;
}

}  // namespace

bool MonView::take(const char* data, std::size_t n) {
  json j = json::parse(data, data + n, nullptr, false);
  const std::string cls = j.is_object() && j.contains("class") && j["class"].is_string()
                              ? j["class"].get<std::string>()
                              : std::string();
  if (cls == "NAV") {
    nav_ = std::move(j);
    ++nav_count_;
  } else if (cls == "STATUS") {
    status_ = std::move(j);
    ++status_count_;
  } else {
    ++other_count_;
    return false;
  }
  return true;
}

std::string MonView::screen(int width) const {
  Lines L(width);
  L.add("navtool mon: " + (has_nav() ? field(nav_, "device") : field(status_, "device")) +
        "   NAV " + std::to_string(nav_count_) + "  STATUS " + std::to_string(status_count_) +
        "  other " + std::to_string(other_count_));
  if (has_nav()) nav_lines(L, nav_);
  else L.add("(no NAV datagram yet)");
  if (has_status()) status_lines(L, status_);
  else L.add("(no STATUS datagram yet)");
  return L.str();
}

std::string MonView::summary() const {
  std::ostringstream o;
  const json& n = nav_;
  o << field(n, "time") << " " << (has_nav() ? field(n, "navd_mode") : field(status_, "navd_mode"))
    << " lat " << field(n, "lat", 7) << " lon " << field(n, "lon", 7) << " h " << field(n, "altHAE", 2)
    << " rpy " << field(n, "roll", 2) << " " << field(n, "pitch", 2) << " " << field(n, "heading", 2);
  if (has_nav() && n.value("sigma_n_m", json()).is_number() && n.value("sigma_e_m", json()).is_number()) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", std::hypot(n["sigma_n_m"].get<double>(), n["sigma_e_m"].get<double>()));
    o << " sigma_h " << b;
  }
  if (has_status()) {
    o << " |";
    for (const json& e : status_.value("sensors", json::array()))
      o << " " << field(e, "name") << " " << field(e, "rate_hz", 1) << "Hz" << (e.value("stale", false) ? "(stale)" : "");
    o << " | drops " << sum_of(status_, "queues", "drops") << " decode_errors "
      << sum_of(status_, "sensors", "decode_errors");
  }
  return o.str();
}

}  // namespace navd::mon
