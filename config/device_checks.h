// After the [*.device] keys are read: the decoder settings that follow from
// other keys (the magnetometer's line speed from its link, whether the filter
// or the IMU decoder applies the thermal model), then each device's own
// validation, as ConfigErrors naming the file and section. Internal to navconfig.
#pragma once

#include <functional>
#include <string>

#include "config/config_loader.h"

namespace navd::config_detail {

/// line_of(dotted key or section) is its line in the file, 0 when absent.
void finish_devices(NavdConfig& c, const std::string& file,
                    const std::function<int(const std::string&)>& line_of);

}  // namespace navd::config_detail
