// MJPEG over HTTP on the loopback interface, see mjpeg_server.h.
#include "io/mjpeg_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "common/errors.h"

namespace robocop::io {

namespace {

constexpr const char* kPath = "/video.mjpg";
constexpr const char* kBoundary = "robocopframe";
constexpr int kPollMs = 50;        // wakes this often to enforce request timeouts and see stop_
constexpr int kListenBacklog = 8;  // pending connections the kernel holds before accept()

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

}  // namespace

struct MjpegServer::Client {
  int fd = -1;
  bool streaming = false;
  double accepted_s = 0.0;
  std::string request;
  std::vector<std::uint8_t> out;  // bytes not yet written
  std::size_t out_done = 0;
  std::uint64_t seq_sent = 0;
};

MjpegServer::MjpegServer(int port, MjpegServerLimits limits) : limits_(limits) {
  if (port < 0 || port > 65535) throw InputError("camera stream port " + std::to_string(port) + " is not in 0..65535");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("camera stream: socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, kListenBacklog) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw InputError("camera stream port " + std::to_string(port) + " on 127.0.0.1: " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  set_nonblocking(listen_fd_);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  thread_ = std::thread([this] { serve(); });
}

MjpegServer::~MjpegServer() {
  stop_ = true;
  const std::uint64_t one = 1;
  if (::write(wake_fd_, &one, sizeof one) < 0) {
    // The server thread still sees stop_ within kPollMs.
  }
  thread_.join();
  ::close(wake_fd_);
  ::close(listen_fd_);
}

std::string MjpegServer::url() const { return "http://127.0.0.1:" + std::to_string(port_) + kPath; }

void MjpegServer::publish(std::vector<std::uint8_t> jpeg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_ = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg));
    ++frame_seq_;
  }
  const std::uint64_t one = 1;
  if (::write(wake_fd_, &one, sizeof one) < 0) {
    // An eventfd only fails to count past 2^64 - 2: the thread is awake anyway.
  }
}

void MjpegServer::accept_clients(std::vector<Client>& clients) {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    if (static_cast<int>(clients.size()) >= limits_.max_clients) {
      ::close(fd);  // bounded: a client beyond the limit is refused at once
      continue;
    }
    // Each frame goes out as soon as it is written: without this, Nagle's
    // algorithm holds a frame back until the previous one is acknowledged,
    // and the receiver's delayed ACK (40 ms) delays every other frame.
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    Client c;
    c.fd = fd;
    c.accepted_s = now_s();
    clients.push_back(std::move(c));
  }
}

// Reads what the client sent; false closes it. A complete GET for kPath
// starts the stream; anything else gets an error status and is closed.
bool MjpegServer::handle_request(Client& c, double now) {
  char buf[512];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n == 0) return false;
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      return false;
    }
    if (c.streaming) continue;  // a streaming client's bytes are ignored
    c.request.append(buf, static_cast<std::size_t>(n));
    if (c.request.size() > limits_.request_max_bytes) return false;
  }
  if (c.streaming) return true;
  if (c.request.find("\r\n\r\n") == std::string::npos) return now - c.accepted_s < limits_.request_timeout_s;
  const std::string line = c.request.substr(0, c.request.find("\r\n"));
  const bool ok = line.rfind(std::string("GET ") + kPath + " ", 0) == 0 ||
                  line.rfind(std::string("GET ") + kPath + "?", 0) == 0;
  if (!ok) {
    const std::string reply = "HTTP/1.0 404 Not Found\r\nContent-Type: text/plain\r\nConnection: close\r\n\r\n"
                              "robocop camera: GET " + std::string(kPath) + "\r\n";
    ::send(c.fd, reply.data(), reply.size(), MSG_NOSIGNAL);
    return false;
  }
  c.streaming = true;
  c.out = bytes_of(std::string("HTTP/1.0 200 OK\r\nServer: robocop\r\nConnection: close\r\n"
                               "Cache-Control: no-cache\r\nPragma: no-cache\r\n"
                               "Content-Type: multipart/x-mixed-replace; boundary=") + kBoundary + "\r\n\r\n");
  c.out_done = 0;
  ++served_;
  return true;
}

// Writes what the socket takes now; false when the client is gone.
bool MjpegServer::send_pending(Client& c) {
  while (c.out_done < c.out.size()) {
    const ssize_t n = ::send(c.fd, c.out.data() + c.out_done, c.out.size() - c.out_done, MSG_NOSIGNAL);
    if (n > 0) {
      c.out_done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
  c.out.clear();
  c.out_done = 0;
  return true;
}

void MjpegServer::serve() {
  std::vector<Client> clients;
  std::vector<pollfd> fds;
  while (!stop_) {
    fds.assign({{listen_fd_, POLLIN, 0}, {wake_fd_, POLLIN, 0}});
    for (const Client& c : clients)
      fds.push_back({c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
    if (::poll(fds.data(), fds.size(), kPollMs) < 0 && errno != EINTR) break;
    std::uint64_t wakes = 0;
    if (::read(wake_fd_, &wakes, sizeof wakes) < 0) {
      // Nothing published since the last look.
    }
    std::shared_ptr<const std::vector<std::uint8_t>> frame;
    std::uint64_t seq = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      frame = frame_;
      seq = frame_seq_;
    }
    const double now = now_s();
    for (Client& c : clients) {
      bool alive = handle_request(c, now);
      if (alive && c.streaming && c.out.empty() && frame && seq != c.seq_sent) {
        const std::string head = std::string("--") + kBoundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                                 std::to_string(frame->size()) + "\r\n\r\n";
        c.out = bytes_of(head);
        c.out.insert(c.out.end(), frame->begin(), frame->end());
        c.out.push_back('\r');
        c.out.push_back('\n');
        c.seq_sent = seq;
        ++frames_sent_;
      }
      if (alive) alive = send_pending(c);
      if (!alive) {
        ::close(c.fd);
        c.fd = -1;
      }
    }
    std::erase_if(clients, [](const Client& c) { return c.fd < 0; });
    accept_clients(clients);
    clients_ = static_cast<int>(std::count_if(clients.begin(), clients.end(), [](const Client& c) { return c.streaming; }));
  }
  for (Client& c : clients) ::close(c.fd);
  clients_ = 0;
}

}  // namespace robocop::io
