// After the [output.udp] keys are read: each destination parses as an IPv4
// address and port, the talker is two letters, the multicast interface is an
// address. ConfigErrors name the file, line and key. Internal to navconfig.
#pragma once

#include <functional>
#include <string>

#include "config/config_loader.h"

namespace navd::config_detail {

/// line_of(dotted key) is its line in the file, 0 when absent.
void finish_outputs(const NavdConfig& c, const std::string& file,
                    const std::function<int(const std::string&)>& line_of);

}  // namespace navd::config_detail
