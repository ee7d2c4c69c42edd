// The files of a record folder, written whole: a reader (or a crash) never
// leaves a half-written file under its final name.
//
// check_record_folder() is the check made before a run starts: the folder
// exists or can be made, is a folder (not a file), and a file can be created
// in it; otherwise an InputError names the folder and what is wrong.
// write_image_atomically() encodes an image by the name's extension (.png,
// .jpg) and writes it through config::write_file_atomically (temporary file,
// then rename). StreamFile is a file written piece by piece (a JSON-lines
// log): its bytes go to NAME.tmp, commit() flushes it to disk and renames it
// to NAME; destroyed uncommitted (the run failed or was interrupted), it
// deletes the temporary, so no .tmp file is left behind.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace robocop::report {

// Throws InputError (exit 2) naming `dir` when it cannot hold a recording;
// creates it (and its parents) if missing. `flag` names the option in the message ("--record").
void check_record_folder(const std::string& dir, const std::string& flag);

// Throws std::runtime_error naming the path when encoding or writing fails.
void write_image_atomically(const std::string& path, const cv::Mat& image);

class StreamFile {
public:
  // Throws std::runtime_error if PATH.tmp cannot be created.
  explicit StreamFile(std::string path);
  ~StreamFile();
  StreamFile(const StreamFile&) = delete;
  StreamFile& operator=(const StreamFile&) = delete;

  // One line; the newline is added. Throws on a write error.
  void line(std::string_view text);
  // Flushes, syncs and renames into place; later writes are errors.
  void commit();
  const std::string& path() const { return path_; }

private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

}  // namespace robocop::report
