# navd::core: what every layer shares (sample types, time, units, geodetic
# types, the thermal model's form). Headers only; Eigen only.
navd_library(navcore EXPORT core INTERFACE PUBLIC Eigen3::Eigen)
