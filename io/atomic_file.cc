#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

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
  staging_ = (path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(getpid()))).string();
}

StagingDirectory::~StagingDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

bool IdentifyDirectory(const std::string& path, DirectoryIdentity* identity) {
  struct stat status;
  if (stat(path.c_str(), &status) != 0 || !S_ISDIR(status.st_mode)) return false;
  identity->device = status.st_dev;
  identity->inode = status.st_ino;
  identity->change_seconds = status.st_ctim.tv_sec;
  identity->change_nanoseconds = status.st_ctim.tv_nsec;
  return true;
}

namespace {

bool HasMarker(const fs::path& directory) {
  std::error_code code;
  return fs::is_regular_file(directory / kOutputMarker, code);
}

// A hidden sibling another run left: ".NAME.partial-PID" (its staging
// directory; after an exchange, the result it replaced), ".NAME.platebif-old-PID"
// (the result it moved aside) or ".NAME.partial-PID-old" (the same, as
// earlier versions named it, without a marker).
struct Leftover {
  fs::path path;
  bool complete = false;     // a whole result: the marker, or a moved-aside old result
  bool moved_aside = false;  // an old result moved aside (not a staging directory)
};

// The PID in a leftover's name, or -1 if `suffix` is not one.
long LeftoverPid(std::string suffix, bool* moved_aside) {
  *moved_aside = false;
  if (suffix.size() > 4 && suffix.compare(suffix.size() - 4, 4, "-old") == 0) {
    suffix.resize(suffix.size() - 4);
    *moved_aside = true;
  }
  if (suffix.empty() || suffix.size() > 9 || suffix.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(suffix);
}

// Leftovers of runs that no longer run (a live PID's may be in use right now).
std::vector<Leftover> DeadLeftovers(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string name = target.filename().string();
  const std::string partial = "." + name + ".partial-", old = "." + name + ".platebif-old-";
  std::vector<Leftover> found;
  std::error_code code;
  for (fs::directory_iterator it(parent, code), end; !code && it != end; it.increment(code)) {
    const std::string entry = it->path().filename().string();
    bool moved_aside = false;
    long pid = -1;
    if (entry.rfind(partial, 0) == 0) {
      pid = LeftoverPid(entry.substr(partial.size()), &moved_aside);
    } else if (entry.rfind(old, 0) == 0) {
      pid = LeftoverPid(entry.substr(old.size()) + "-old", &moved_aside);
    }
    if (pid < 0) continue;
    if (pid != getpid() && !(kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) continue;
    std::error_code ignored;
    if (!fs::is_directory(fs::symlink_status(it->path(), ignored))) continue;
    found.push_back({it->path(), moved_aside || HasMarker(it->path()), moved_aside});
  }
  return found;
}

// With no target, the newest complete leftover becomes the target;
// then whatever is left is removed, a complete copy only while the target
// is a platebif result (so the only copy of a result is never deleted).
// True if a result was recovered.
bool RecoverAndClean(const fs::path& target) {
  std::vector<Leftover> leftovers = DeadLeftovers(target);
  std::error_code code;
  bool recovered = false;
  if (!fs::exists(fs::symlink_status(target, code))) {
    // The newest result: a finished staging directory (written after the
    // result it was to replace) before a moved-aside one, then by time.
    const Leftover* newest = nullptr;
    const auto newer = [&code](const Leftover& a, const Leftover& b) {
      if (a.moved_aside != b.moved_aside) return !a.moved_aside;
      return fs::last_write_time(a.path, code) > fs::last_write_time(b.path, code);
    };
    for (const Leftover& leftover : leftovers) {
      if (leftover.complete && (newest == nullptr || newer(leftover, *newest))) newest = &leftover;
    }
    if (newest != nullptr) {
      fs::rename(newest->path, target, code);
      recovered = !code;
    }
  }
  // A complete copy goes only when the target is a platebif result too (a
  // directory the user put in its place is no copy of it).
  const bool target_is_result = fs::is_directory(fs::symlink_status(target, code)) && HasMarker(target);
  for (const Leftover& leftover : leftovers) {
    if (leftover.complete && !target_is_result) continue;
    std::error_code ignored;
    fs::remove_all(leftover.path, ignored);
  }
  return recovered;
}

}  // namespace

void StagingDirectory::StopHereIfTesting(int step) const {
  if (kill_before_step_ == step) raise(SIGKILL);
}

// Only an output directory of platebif (or an empty directory) may be
// replaced: never a file, a link, or a directory of someone's own files.
bool StagingDirectory::RefuseForeignTarget(std::string* error) {
  std::error_code code;
  const fs::file_status status = fs::symlink_status(target_, code);
  if (!fs::exists(status)) return false;
  // Every command that writes a directory comes here, with or without a --force of its own (modes --shapes and
  // converge --plot replace without one): the rule names no option.
  const std::string rule = "; platebif replaces only an output directory it wrote (one holding " +
                           std::string(kOutputMarker) + "): give another output directory, or move " + target_ +
                           " away yourself";
  std::string what;
  if (fs::is_symlink(status)) {
    what = target_ + " is a symbolic link, not an output directory of platebif";
  } else if (!fs::is_directory(status)) {
    what = target_ + " is a file, not an output directory of platebif";
  } else if (!HasMarker(target_) && !fs::is_empty(target_, code)) {
    what = target_ + " is a directory platebif did not write (it has no " + std::string(kOutputMarker) + ")";
  } else {
    return false;
  }
  refused_ = true;
  if (error) *error = what + rule;
  return true;
}

bool StagingDirectory::Open(bool replace_existing, std::string* error) {
  replace_existing_ = replace_existing;
  refused_ = false;
  std::error_code code;
  const fs::path parent = fs::path(target_).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, code)) {
    fs::create_directories(parent, code);
    if (code || !fs::is_directory(parent)) {
      if (error) {
        *error = "cannot create output directory " + target_ + ": " +
                 (code ? code.message() : parent.string() + " is not a directory");
      }
      return false;
    }
  }
  const bool recovered = RecoverAndClean(fs::path(target_));
  if (RefuseForeignTarget(error)) return false;
  if (fs::exists(fs::symlink_status(target_, code)) && !replace_existing_) {
    refused_ = true;
    if (error) {
      *error = "output directory " + target_ + " exists" +
               (recovered ? " (recovered: an earlier replace of it was killed)" : "") + "; pass --force to replace it";
    }
    return false;
  }
  fs::remove_all(staging_, code);
  if (!fs::create_directory(staging_, code)) {
    if (error) *error = "cannot create " + staging_ + ": " + code.message();
    return false;
  }
  return true;
}

// The target is there (the old result): exchange it with the staging
// directory in one step, or fall back to two renames.
bool StagingDirectory::SwapIntoPlace(std::string* error) {
  if (exchange_) {
    StopHereIfTesting(2);
    if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      StopHereIfTesting(4);
      std::error_code ignored;
      fs::remove_all(staging_, ignored);  // now the old result
      return true;
    }
    // ENOTSUP and EOPNOTSUPP are one value on Linux, two on other systems.
    // NOLINTNEXTLINE(misc-redundant-expression)
    const bool unsupported = errno == ENOTSUP || errno == EOPNOTSUPP;
    if (errno != EINVAL && errno != ENOSYS && !unsupported) {
      if (error) *error = "cannot exchange " + staging_ + " with " + target_ + ": " + std::strerror(errno);
      return false;
    }
  }
  const fs::path target(target_);
  const fs::path retired =
      target.parent_path() / ("." + target.filename().string() + ".platebif-old-" + std::to_string(getpid()));
  std::error_code code;
  StopHereIfTesting(2);
  fs::rename(target, retired, code);
  if (code) {
    if (error) *error = "cannot move the old " + target_ + " aside: " + code.message();
    return false;
  }
  StopHereIfTesting(3);
  fs::rename(staging_, target_, code);
  if (code) {
    if (error) *error = "cannot rename " + staging_ + " to " + target_ + ": " + code.message();
    std::error_code ignored;
    fs::rename(retired, target_, ignored);  // put the old result back
    return false;
  }
  committed_ = true;
  StopHereIfTesting(4);
  fs::remove_all(retired, code);
  return true;
}

// No target: one rename that fails rather than replace one made meanwhile.
bool StagingDirectory::RenameIntoPlace(std::string* error) {
  StopHereIfTesting(2);
  int result = renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE);
  if (result != 0 && (errno == EINVAL || errno == ENOSYS)) result = rename(staging_.c_str(), target_.c_str());
  if (result != 0) {
    if (error) *error = "cannot rename " + staging_ + " to " + target_ + ": " + std::strerror(errno);
    return false;
  }
  committed_ = true;
  return true;
}

bool StagingDirectory::Commit(std::string* error) {
  StopHereIfTesting(1);
  if (!WriteFileAtomically((fs::path(staging_) / kOutputMarker).string(),
                           "An output directory of platebif: `--force` may replace it.\n", error)) {
    return false;
  }
  std::error_code code;
  if (!fs::exists(fs::symlink_status(target_, code))) return RenameIntoPlace(error);
  if (!replace_existing_) {
    if (error) *error = "output directory " + target_ + " appeared meanwhile; pass --force to replace it";
    return false;
  }
  if (RefuseForeignTarget(error)) return false;
  return SwapIntoPlace(error);
}

}  // namespace platebif
