// wsan/detail/atomic_file.hpp — write a result file so that it is either whole or absent:
// write to "<path>.tmp.<pid>", flush, then rename over <path> (atomic on POSIX within one file system).
#pragma once

#include <cstdio>      // std::rename, std::remove
#include <fstream>     // std::ofstream
#include <functional>  // std::function
#include <stdexcept>   // std::runtime_error
#include <string>      // std::string
#include <unistd.h>    // getpid

namespace wsan::detail {

/// Calls write(stream) on a temporary file and renames it to `path` on success. On any failure
/// (exception from write, I/O error) the temporary is removed, `path` is untouched, and it throws.
inline void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open \"" + tmp + "\" for writing");
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("write error on \"" + tmp + "\"");
    out.close();
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename \"" + tmp + "\" to \"" + path + "\"");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace wsan::detail
