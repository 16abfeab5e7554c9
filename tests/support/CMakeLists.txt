# navtestsupport: what the tests share (the allocation counter, temporary
# directories, running navtool and navd as processes, the cached van drive).
# Every test links it; alloc_counter.o, which interposes malloc, is pulled
# only into the executables that count.
add_library(navtestsupport STATIC alloc_counter.cpp van_drive.cpp)
target_include_directories(navtestsupport PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(navtestsupport PRIVATE NAVD_BINARY_DIR="${PROJECT_BINARY_DIR}")
