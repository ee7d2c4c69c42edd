#include "report/record_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "config/atomic_file.h"

namespace robocop::report {

namespace fs = std::filesystem;

void check_record_folder(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError(flag + ": expected a folder name");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(flag + " " + dir + ": is a file, expected a folder (or a name to create one)");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(flag + " " + dir + ": cannot create the folder (" + ec.message() + ")");
  const fs::path probe = fs::path(dir) / (".robocop-write-test." + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw InputError(flag + " " + dir + ": cannot write in the folder (" + std::strerror(errno) + ")");
  std::fclose(f);
  fs::remove(probe, ec);
}

void write_image_atomically(const std::string& path, const cv::Mat& image) {
  const std::string ext = fs::path(path).extension().string();
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, bytes);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot encode the image (" + e.msg + ")");
  }
  if (!ok) throw std::runtime_error(path + ": cannot encode the image as " + ext);
  config::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

StreamFile::StreamFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  file_ = std::fopen(tmp_.c_str(), "w");
  if (!file_) throw std::runtime_error(tmp_ + ": cannot create the file (" + std::strerror(errno) + ")");
}

StreamFile::~StreamFile() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(tmp_.c_str());
}

void StreamFile::line(std::string_view text) {
  if (!file_) throw std::runtime_error(path_ + ": written after it was committed");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fputc('\n', file_) == EOF)
    throw std::runtime_error(tmp_ + ": cannot write (" + std::strerror(errno) + ")");
}

void StreamFile::commit() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int err = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot write the file (" + std::strerror(ok ? errno : err) + ")");
  }
}

}  // namespace robocop::report
