#include "core/atomic_file.h"

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace platebif {
namespace fs = std::filesystem;

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error) {
  const fs::path target(path);
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      if (error) *error = "cannot create " + temporary.string() + ": " + std::strerror(errno);
      return false;
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      if (error) *error = "cannot write " + temporary.string() + ": " + std::strerror(errno);
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code code;
  fs::rename(temporary, target, code);
  if (code) {
    if (error) *error = "cannot rename " + temporary.string() + " to " + path + ": " + code.message();
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return false;
  }
  return true;
}

StagingDirectory::StagingDirectory(std::string target) : target_(std::move(target)) {
  fs::path path(target_);
  if (path.filename().empty()) path = path.parent_path();  // "out/" -> "out"
  target_ = path.string();
  staging_ = (path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(getpid())))
                 .string();
}

StagingDirectory::~StagingDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

namespace {

// A staging directory left by a killed run (SIGKILL, power cut) is named
// ".NAME.partial-PID" with a PID that no longer runs: removed by the next run
// into the same target, so leftovers do not accumulate. A live PID's is kept
// (another run may be writing there right now).
void RemoveAbandonedStaging(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = "." + target.filename().string() + ".partial-";
  std::error_code code;
  for (fs::directory_iterator it(parent, code), end; !code && it != end; it.increment(code)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    std::string digits = name.substr(prefix.size());
    if (digits.size() > 4 && digits.compare(digits.size() - 4, 4, "-old") == 0) digits.resize(digits.size() - 4);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == getpid() || (kill(pid, 0) != 0 && errno == ESRCH)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

}  // namespace

bool StagingDirectory::Open(bool replace_existing, std::string* error) {
  replace_existing_ = replace_existing;
  std::error_code code;
  if (fs::exists(target_, code) && !replace_existing_) {
    if (error) *error = "output directory " + target_ + " exists; pass --force to replace it";
    return false;
  }
  const fs::path parent = fs::path(target_).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, code)) {
    fs::create_directories(parent, code);
    if (code || !fs::is_directory(parent)) {
      if (error) *error = "cannot create output directory " + target_ + ": " + parent.string() + " is not a directory";
      return false;
    }
  }
  RemoveAbandonedStaging(fs::path(target_));
  fs::remove_all(staging_, code);
  if (!fs::create_directory(staging_, code)) {
    if (error) *error = "cannot create " + staging_ + ": " + code.message();
    return false;
  }
  return true;
}

bool StagingDirectory::Commit(std::string* error) {
  std::error_code code;
  // The old result is renamed aside, not deleted, before the new one takes
  // its place: a kill between the two renames leaves the target absent (and
  // the old one hidden beside it), never half of either.
  fs::path retired;
  if (fs::exists(target_, code)) {
    if (!replace_existing_) {
      if (error) *error = "output directory " + target_ + " appeared meanwhile; pass --force to replace it";
      return false;
    }
    const fs::path target(target_);
    retired = target.parent_path() / ("." + target.filename().string() + ".partial-" + std::to_string(getpid()) +
                                      "-old");
    fs::remove_all(retired, code);
    fs::rename(target, retired, code);
    if (code) {
      if (error) *error = "cannot move the old " + target_ + " aside: " + code.message();
      return false;
    }
  }
  fs::rename(staging_, target_, code);
  if (code) {
    if (error) *error = "cannot rename " + staging_ + " to " + target_ + ": " + code.message();
    std::error_code ignored;
    if (!retired.empty()) fs::rename(retired, target_, ignored);  // put the old result back
    return false;
  }
  committed_ = true;
  if (!retired.empty()) fs::remove_all(retired, code);
  return true;
}

}  // namespace platebif
