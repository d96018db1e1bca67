// Writing outputs so that a failed or interrupted run never leaves a partial file in place of a good
// one: every file is written to a temporary name beside it and renamed over the final name only when
// complete; a folder is built beside its final place and moved there only when complete.
//
// This protects against write errors (a full or size-limited file system), errors found while writing
// and a process that is killed; not against a power loss (nothing is fsync'ed). Temporary names are
// "<name>.famc-tmp-<pid>-<n>", in the same folder (so that the rename stays on one file system).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace famc {

// Writes `data` to `path` + a temporary suffix and renames it to `path`, replacing an existing file.
// Throws std::runtime_error naming the file when the temporary cannot be created or written, or the
// rename fails; neither file is then changed or left behind.
void write_file_atomically(const std::string& path, std::string_view data);

// A folder built under a temporary name beside `dir` and moved to `dir` by commit(). Destroyed
// without commit() (an error, an exception), it removes everything it holds and `dir` is unchanged.
class StagedFolder {
 public:
  // Creates the temporary folder. Throws std::runtime_error when it cannot be created (e.g. the parent
  // of `dir` does not exist).
  explicit StagedFolder(std::string dir);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Where to write the folder's files.
  const std::string& path() const { return staging_; }

  // Moves the staged folder to `dir`. An existing `dir` (the caller decides whether it may be
  // replaced) is first renamed aside and removed only once the new folder is in place; if moving the
  // new one fails, the old one is put back. Throws std::runtime_error naming the folder on failure.
  void commit();

 private:
  std::string dir_, staging_;
  bool committed_ = false;
};

// A name beside `path` for a temporary file or folder: path + ".famc-tmp-<pid>-<n>".
std::string temporary_name(const std::string& path);

}  // namespace famc
