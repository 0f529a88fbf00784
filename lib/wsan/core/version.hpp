// wsan/core/version.hpp — the library version (kept equal to project(VERSION) in CMakeLists.txt; a unit test checks it).
#pragma once

#define WSAN_VERSION_MAJOR 0
#define WSAN_VERSION_MINOR 2
#define WSAN_VERSION_PATCH 0
#define WSAN_VERSION "0.2.0"
