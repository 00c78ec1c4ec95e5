#ifndef PLATEBIF_CORE_ATOMIC_FILE_H_
#define PLATEBIF_CORE_ATOMIC_FILE_H_

#include <string>

namespace platebif {

// Writes `contents` to `path` through a temporary file in the same directory
// and a rename, so the file is either complete or absent (or its old version).
// False with the reason on failure; no temporary file is left behind.
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

// An output directory that appears complete or not at all: files are written
// into a hidden sibling staging directory, which Commit() renames to the
// target. Destroying an uncommitted one removes the staging directory.
class StagingDirectory {
 public:
  // Does not touch the file system; call Open().
  explicit StagingDirectory(std::string target);
  ~StagingDirectory();
  StagingDirectory(const StagingDirectory&) = delete;
  StagingDirectory& operator=(const StagingDirectory&) = delete;

  // Creates the staging directory. replace_existing: an existing target is
  // replaced at Commit(); otherwise an existing target is an error here.
  bool Open(bool replace_existing, std::string* error);
  // Where to write the files.
  const std::string& path() const { return staging_; }
  const std::string& target() const { return target_; }
  bool Commit(std::string* error);

 private:
  std::string target_;
  std::string staging_;
  bool replace_existing_ = false;
  bool committed_ = false;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_ATOMIC_FILE_H_
