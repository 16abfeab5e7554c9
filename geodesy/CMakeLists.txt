# navd::geodesy: WGS84 geodetic <-> ECEF, through GeographicLib.
navd_library(navgeodesy EXPORT geodesy SOURCES wgs84.cpp PUBLIC navcore GeographicLib::GeographicLib)
