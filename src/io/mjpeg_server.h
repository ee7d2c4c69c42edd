// A camera served as MJPEG over HTTP, the way a phone's camera app serves
// one: `GET /video.mjpg` answers `multipart/x-mixed-replace` with one JPEG
// part per published frame, so cv::VideoCapture (FFmpeg), a browser or VLC
// can open http://127.0.0.1:PORT/video.mjpg.
//
// Guarantees: it listens on the loopback interface only (127.0.0.1); port 0
// picks a free port (port() tells which). It is bounded: at most
// MjpegServerLimits::max_clients connections at once (more are closed at
// once), a request must arrive complete within request_timeout_s and
// request_max_bytes, and a client that reads slower than frames are
// published skips frames — only the newest frame waits for it, so no
// client's backlog exceeds one frame. Any path but /video.mjpg gets 404. All
// socket work happens on one server thread; publish() only swaps the newest
// frame in and wakes that thread, so the producer never blocks on a client.
// The destructor stops the thread and closes every socket. A port that
// cannot be bound is an InputError naming it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace robocop::io {

struct MjpegServerLimits {
  int max_clients = 4;               // enough for a robot, a browser and a recorder
  double request_timeout_s = 2.0;    // a client that has not sent its request by then is closed
  std::size_t request_max_bytes = 2048;  // an HTTP GET with headers fits; more is not a camera client
};

class MjpegServer {
public:
  explicit MjpegServer(int port, MjpegServerLimits limits = {});
  ~MjpegServer();
  MjpegServer(const MjpegServer&) = delete;
  MjpegServer& operator=(const MjpegServer&) = delete;

  int port() const { return port_; }
  std::string url() const;  // http://127.0.0.1:PORT/video.mjpg

  // The newest frame, JPEG-encoded; every streaming client gets it next.
  void publish(std::vector<std::uint8_t> jpeg);

  int clients() const { return clients_.load(); }           // streaming now
  std::uint64_t clients_served() const { return served_.load(); }  // ever started streaming
  std::uint64_t frames_sent() const { return frames_sent_.load(); }

private:
  struct Client;
  void serve();
  void accept_clients(std::vector<Client>& clients);
  bool handle_request(Client& c, double now_s);
  bool send_pending(Client& c);

  MjpegServerLimits limits_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  int port_ = 0;
  std::mutex mutex_;
  std::shared_ptr<const std::vector<std::uint8_t>> frame_;  // guarded by mutex_
  std::uint64_t frame_seq_ = 0;                              // guarded by mutex_
  std::atomic<bool> stop_{false};
  std::atomic<int> clients_{0};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<std::uint64_t> frames_sent_{0};
  std::thread thread_;
};

}  // namespace robocop::io
