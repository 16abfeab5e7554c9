# navd::io: the CSV formats of docs/formats.md (and the KF-GINS text formats),
# and the number formatting they share. Core types only.
file(GLOB NAVIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
navd_library(navio EXPORT io SOURCES ${NAVIO_SOURCES} PUBLIC navcore)
