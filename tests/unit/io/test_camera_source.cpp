// io::CameraSource on OpenCV's real VideoCapture: MJPG files and image
// sequences written here with OpenCV's writers, and an MJPEG-over-HTTP
// stream from io::MjpegServer. What matters: every frame comes through in
// order and then the end is reported; the colour-tracking settings are
// reported (none applies to a file: said, not failed); a frame size other
// than the robot file's and a source that does not open are InputErrors
// naming the source.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../../common/test_media.h"
#include "common/errors.h"
#include "io/camera_source.h"
#include "io/mjpeg_server.h"

namespace {

namespace fs = std::filesystem;
using robocop::io::CameraSource;
using robocop::io::SourceKind;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("robocop_camera_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string error_of(const std::string& source, const robocop::robot::CameraParams& cam) {
  try {
    CameraSource c(source, cam);
  } catch (const robocop::InputError& e) {
    return e.what();
  }
  return "";
}

// Mean absolute difference per channel value, for lossy (JPEG) round trips.
double mean_diff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total() * 3); }

}  // namespace

TEST(CameraSource, ClassifiesSources) {
  EXPECT_EQ(robocop::io::classify_source("0"), SourceKind::Device);
  EXPECT_EQ(robocop::io::classify_source("/dev/video2"), SourceKind::Device);
  EXPECT_EQ(robocop::io::classify_source("http://192.168.1.5:8080/video"), SourceKind::Stream);
  EXPECT_EQ(robocop::io::classify_source("rtsp://cam/stream"), SourceKind::Stream);
  EXPECT_EQ(robocop::io::classify_source("frames/%04d.png"), SourceKind::Sequence);
  EXPECT_EQ(robocop::io::classify_source("run1.avi"), SourceKind::File);
}

TEST(CameraSource, VideoFileGivesEveryFrameThenEndsAndAcceptsNoSettings) {
  TempDir dir;
  const fs::path video = dir.path / "clip.avi";
  robocop::testing::write_test_video(video, 20, 0, 30.0);
  robocop::robot::CameraParams cam;
  cam.exposure = 40;  // asks for a manual exposure too
  CameraSource source(video.string(), cam);
  EXPECT_EQ(source.kind(), SourceKind::File);
  EXPECT_FALSE(source.live());
  EXPECT_NEAR(source.fps(), 30.0, 1e-6);
  ASSERT_EQ(source.settings().size(), 3u);  // auto_exposure, exposure, auto_white_balance
  for (const auto& s : source.settings()) {
    EXPECT_FALSE(s.applied) << s.key;
    EXPECT_EQ(s.note, "a video file has no camera controls") << s.key;
  }
  cv::Mat f;
  int n = 0;
  while (source.read(f)) {
    EXPECT_EQ(robocop::testing::frame_index(f), n);
    EXPECT_LT(mean_diff(f, robocop::testing::test_frame(n, 320, 240)), 3.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, 20);
  EXPECT_EQ(source.end_reason(), "end of the video file");
}

TEST(CameraSource, ImageSequenceUsesTheRobotsRate) {
  TempDir dir;
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f%04d.png", i);
    cv::imwrite((dir.path / name).string(), robocop::testing::test_frame(i, 320, 240));
  }
  robocop::robot::CameraParams cam;
  cam.rate_hz = 12.5;
  CameraSource source((dir.path / "f%04d.png").string(), cam);
  EXPECT_EQ(source.kind(), SourceKind::Sequence);
  EXPECT_NEAR(source.fps(), 12.5, 1e-9) << "a sequence states no rate: the robot file's";
  cv::Mat f;
  int n = 0;
  while (source.read(f)) {
    EXPECT_EQ(cv::norm(f, robocop::testing::test_frame(n, 320, 240), cv::NORM_INF), 0.0) << "PNG is lossless";
    ++n;
  }
  EXPECT_EQ(n, 5);
}

TEST(CameraSource, BadSourcesAreInputErrorsNamingThem) {
  TempDir dir;
  const robocop::robot::CameraParams cam;
  const fs::path video = dir.path / "big.avi";
  robocop::testing::write_test_video(video, 3, 0, 30.0, 640, 480);
  const std::string size = error_of(video.string(), cam);
  EXPECT_NE(size.find("gives 640x480 frames, the robot file's camera is 320x240"), std::string::npos) << size;
  const std::string missing = error_of((dir.path / "nope.avi").string(), cam);
  EXPECT_NE(missing.find("nope.avi': no such video file"), std::string::npos) << missing;
  const fs::path text = dir.path / "notes.avi";
  std::ofstream(text) << "not a video\n";
  const std::string garbage = error_of(text.string(), cam);
  EXPECT_NE(garbage.find("notes.avi"), std::string::npos) << garbage;
  EXPECT_FALSE(garbage.empty());
  const std::string device = error_of("/dev/video97", cam);
  EXPECT_NE(device.find("camera '/dev/video97' (camera device): does not open"), std::string::npos) << device;
  const std::string url = error_of("http://127.0.0.1:9/video.mjpg", cam);  // port 9 (discard): nobody listens
  EXPECT_NE(url.find("'http://127.0.0.1:9/video.mjpg' (network stream): does not open"), std::string::npos) << url;
}

// The MJPEG server as a phone camera app: cv::VideoCapture (FFmpeg) reads
// the frames published, in order; a client that asks for another path gets
// 404 and nothing else.
TEST(MjpegServer, VideoCaptureReadsThePublishedFramesInOrder) {
  robocop::io::MjpegServer server(0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/video.mjpg");
  std::atomic<bool> done{false};
  std::thread producer([&] {
    std::vector<std::uint8_t> jpeg;
    for (int i = 0; !done; ++i) {
      cv::imencode(".jpg", robocop::testing::test_frame(i, 320, 240), jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
      server.publish(jpeg);
      std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
  });
  const robocop::robot::CameraParams cam;
  {
    CameraSource source(server.url(), cam);
    EXPECT_EQ(source.kind(), SourceKind::Stream);
    EXPECT_TRUE(source.live());
    EXPECT_EQ(server.clients(), 1);
    // Each frame carries its index: they come in the order published, none twice.
    int last = -1, frames = 0;
    cv::Mat f;
    for (int i = 0; i < 30 && source.read(f); ++i, ++frames) {
      const int index = robocop::testing::frame_index(f);
      EXPECT_GT(index, last) << "read " << i << " came out of order";
      last = index;
    }
    EXPECT_EQ(frames, 30);
  }
  const std::string bad = "http://127.0.0.1:" + std::to_string(server.port()) + "/other";
  cv::VideoCapture other(bad, cv::CAP_FFMPEG, {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, 2000});
  EXPECT_FALSE(other.isOpened());
  done = true;
  producer.join();
  EXPECT_EQ(server.clients_served(), 1u);
}

namespace {

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Bytes until the peer closes or `timeout_ms` of silence.
std::string read_all(int fd, int timeout_ms, bool* closed) {
  std::string got;
  char buf[4096];
  *closed = false;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return got;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) {
      *closed = true;
      return got;
    }
    got.append(buf, static_cast<std::size_t>(n));
  }
}

void send_text(int fd, const std::string& s) { ASSERT_EQ(::send(fd, s.data(), s.size(), MSG_NOSIGNAL), static_cast<ssize_t>(s.size())); }

}  // namespace

// Bounded: a client past max_clients is closed at once, one that sends no
// request in time is closed, a wrong path gets 404, and a client that reads
// nothing makes the server skip frames for it instead of queueing them.
// read_all returns at a close or after this much silence: generous, so that
// a loaded machine (ctest -j) does not turn a slow close into a failure.
constexpr int kClosedWithin_ms = 3000;
constexpr int kSilence_ms = 1000;
TEST(MjpegServer, LimitsClientsRequestsAndBacklog) {
  robocop::io::MjpegServerLimits limits;
  limits.max_clients = 2;
  // 1 s, not less: under ASan on a loaded machine the server thread was
  // starved past 0.2 s between a connection and its request, and closed the
  // 404 client as silent before reading what it had sent.
  limits.request_timeout_s = 1.0;
  robocop::io::MjpegServer server(0, limits);
  const int a = connect_to(server.port()), b = connect_to(server.port());
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  send_text(a, "GET /video.mjpg HTTP/1.1\r\nHost: x\r\n\r\n");
  send_text(b, "GET /video.mjpg HTTP/1.1\r\nHost: x\r\n\r\n");
  bool closed = false;
  EXPECT_NE(read_all(a, kSilence_ms, &closed).find("multipart/x-mixed-replace; boundary="), std::string::npos);
  const int c = connect_to(server.port());  // the third
  read_all(c, kClosedWithin_ms, &closed);
  EXPECT_TRUE(closed) << "a client past max_clients is refused";
  ::close(c);
  ::close(b);
  const int quiet = connect_to(server.port());
  read_all(quiet, kClosedWithin_ms, &closed);
  EXPECT_TRUE(closed) << "no request within request_timeout_s";
  ::close(quiet);
  const int wrong = connect_to(server.port());
  send_text(wrong, "GET /index.html HTTP/1.0\r\n\r\n");
  EXPECT_EQ(read_all(wrong, kClosedWithin_ms, &closed).rfind("HTTP/1.0 404 Not Found", 0), 0u);
  EXPECT_TRUE(closed);
  ::close(wrong);
  // Client a now reads nothing while 100 large frames go out.
  // One large frame encoded once, so that the loop publishes faster than any
  // socket drains however loaded the machine (encoding each frame under ASan
  // on a busy machine let the sender keep up).
  cv::Mat noise(480, 640, CV_8UC3);
  std::vector<std::uint8_t> jpeg;
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::imencode(".jpg", noise, jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
  for (int i = 0; i < 100; ++i) {
    server.publish(jpeg);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("slow client: %llu of 100 frames (%zu bytes each) queued for it\n",
              static_cast<unsigned long long>(server.frames_sent()), jpeg.size());
  EXPECT_LT(server.frames_sent(), 100u) << "frames are skipped for a client that does not keep up";
  EXPECT_GE(server.frames_sent(), 1u);
  ::close(a);
}
