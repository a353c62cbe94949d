// Writing a result file (a CSV, an HTML report, a rig record, an export):
// a failure is named with the option and the system's reason, and never
// leaves a partial file that looks like a result.
#pragma once

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>

namespace dampsel {

/// Writes `path` through `write`; `what` names the file in messages (the
/// option that gave it, such as "--csv"). Throws std::invalid_argument when
/// the file cannot be opened, and std::runtime_error when writing or closing
/// it fails (a full disk, a quota), having removed the partial file when it
/// is a regular one (not /dev/stdout or a pipe); an exception from `write`
/// passes through, the partial file removed the same way.
inline void WriteOutputFile(const std::string& what, const std::string& path,
                            const std::function<void(std::ostream&)>& write, std::ios::openmode mode = std::ios::out) {
  auto reason = [](int err) { return err != 0 ? " (" + std::generic_category().message(err) + ")" : std::string(); };
  errno = 0;
  std::ofstream file(path, mode);
  if (!file) throw std::invalid_argument(what + ": cannot write '" + path + "'" + reason(errno));
  auto remove_partial = [&path] {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && std::filesystem::remove(path, ec);
  };
  errno = 0;
  try {
    write(file);
  } catch (...) {  // the writer's own error, which the caller reports
    file.close();
    remove_partial();
    throw;
  }
  file.close();  // flushes; a write the system refused sets failbit
  if (file.fail()) {
    const int err = errno;
    const bool removed = remove_partial();
    throw std::runtime_error(what + ": writing '" + path + "' failed" + reason(err) +
                             (removed ? "; the partial file was removed" : ""));
  }
}

}  // namespace dampsel
