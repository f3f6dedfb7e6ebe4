#include "viewer/connection_guard.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace uam::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Threads kept beyond `max_connections`, so that a connection past the limit is answered 503
// at once even while every served connection stalls.
constexpr std::size_t kRefusalThreads = 8;
// How often a waiting connection looks whether the server is stopping: stop() returns within
// about this long however many clients stall.
constexpr std::chrono::milliseconds kStopCheckInterval{100};
// Bytes read from the socket at a time (httplib's request reader asks for one byte at a time).
constexpr std::size_t kReadBufferBytes = 4096;

// A thread for each task while fewer than `most` run; past that a task waits for one to be
// free. Threads are kept until shutdown(), which runs what is queued and joins them.
class ConnectionThreads final : public httplib::TaskQueue {
 public:
  explicit ConnectionThreads(std::size_t most) : most_(most) {}

  void enqueue(std::function<void()> task) override {
    {
      std::lock_guard lock(mutex_);
      tasks_.push_back(std::move(task));
      if (idle_ == 0 && threads_.size() < most_) threads_.emplace_back([this] { work(); });
    }
    wake_.notify_one();
  }

  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock lock(mutex_);
        ++idle_;
        wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
        --idle_;
        if (tasks_.empty()) return;  // stopping, nothing left
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  const std::size_t most_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

std::string address_text(const sockaddr_storage& address, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (address.ss_family == AF_INET) {
    const auto& a = reinterpret_cast<const sockaddr_in&>(address);
    ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof text);
    port = ntohs(a.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& a = reinterpret_cast<const sockaddr_in6&>(address);
    ::inet_ntop(AF_INET6, &a.sin6_addr, text, sizeof text);
    port = ntohs(a.sin6_port);
  }
  return text;
}

// A socket read and written against deadlines: reads of one request must end by
// `transfer` after its first byte, writes of its answer by `transfer` after the first of them.
class DeadlineStream final : public httplib::Stream {
 public:
  DeadlineStream(socket_t sock, const std::atomic<socket_t>& listening, Clock::duration transfer)
      : sock_(sock), listening_(listening), transfer_(transfer) {}

  // Waits up to `idle` for the first byte of the next request; false if the client closed,
  // stayed idle, or the server is stopping. Starts the request's deadlines.
  bool await_request(Clock::duration idle) {
    if (begin_ == end_ && !wait_for(POLLIN, Clock::now() + idle)) return false;
    read_deadline_ = Clock::now() + transfer_;
    writing_ = false;
    return true;
  }

  bool is_readable() const override { return begin_ != end_ || wait_for(POLLIN, read_deadline_); }
  bool is_writable() const override { return wait_for(POLLOUT, write_deadline()); }

  ssize_t read(char* ptr, size_t size) override {
    if (begin_ == end_) {
      if (!wait_for(POLLIN, read_deadline_)) return -1;
      const ssize_t n = ::recv(sock_, buffer_, sizeof buffer_, 0);
      if (n <= 0) return n;
      begin_ = 0;
      end_ = static_cast<std::size_t>(n);
    }
    const std::size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, n);
    begin_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!writing_) {
      writing_ = true;
      write_deadline_ = Clock::now() + transfer_;
    }
    for (std::size_t sent = 0; sent < size;) {
      if (!wait_for(POLLOUT, write_deadline_)) return -1;
      const ssize_t n = ::send(sock_, ptr + sent, size - sent, MSG_NOSIGNAL);
      if (n < 0) return -1;
      sent += static_cast<std::size_t>(n);
    }
    return static_cast<ssize_t>(size);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = address_text(address, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = address_text(address, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  Clock::time_point write_deadline() const {
    return writing_ ? write_deadline_ : Clock::now() + transfer_;
  }

  // Whether the socket is ready for `events` before `deadline`, looking every
  // kStopCheckInterval whether the server is stopping.
  bool wait_for(short events, Clock::time_point deadline) const {
    for (;;) {
      if (listening_.load() == INVALID_SOCKET) return false;
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) return false;
      const auto slice = std::min<Clock::duration>(left, kStopCheckInterval);
      pollfd p{sock_, events, 0};
      const int ready = ::poll(
          &p, 1, static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(slice).count()));
      if (ready > 0) return true;  // ready, or an error or hang-up the next call reports
      if (ready < 0 && errno != EINTR) return false;
    }
  }

  const socket_t sock_;
  const std::atomic<socket_t>& listening_;
  const Clock::duration transfer_;
  Clock::time_point read_deadline_{};
  Clock::time_point write_deadline_{};
  bool writing_ = false;
  char buffer_[kReadBufferBytes];
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
};

// Answers 503 without waiting on the client, and closes.
void refuse(socket_t sock, std::size_t max_connections) {
  const std::string text = "503 the server is serving its most open connections (" +
                           std::to_string(max_connections) +
                           ", uam view --max-connections): try again\n";
  const std::string response =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain; charset=utf-8\r\n"
      "Retry-After: 1\r\nConnection: close\r\nContent-Length: " +
      std::to_string(text.size()) + "\r\n\r\n" + text;
  ::send(sock, response.data(), response.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  ::shutdown(sock, SHUT_WR);
  // What the client already sent is read away, so that closing does not reset the connection
  // (and discard the answer) over unread bytes.
  char sink[kReadBufferBytes];
  while (::recv(sock, sink, sizeof sink, MSG_DONTWAIT) > 0) {
  }
}

}  // namespace

GuardedServer::GuardedServer(ConnectionLimits limits) : limits_(limits) {
  new_task_queue = [most = limits.max_connections + kRefusalThreads] {
    return new ConnectionThreads(most);
  };
}

bool GuardedServer::widen_listen_backlog() {
  // Listening again on a listening socket sets its backlog (listen(2) on Linux).
  return ::listen(svr_sock_, kListenBacklog) == 0;
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  if (open_.fetch_add(1) < limits_.max_connections) {
    serve(sock);
  } else {
    refuse(sock, limits_.max_connections);
    refused_.fetch_add(1);
  }
  open_.fetch_sub(1);
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return true;
}

void GuardedServer::serve(socket_t sock) {
  DeadlineStream stream(sock, svr_sock_,
                        std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(limits_.transfer_seconds)));
  for (std::size_t left = keep_alive_max_count_; left > 0; --left) {
    if (!stream.await_request(std::chrono::seconds(keep_alive_timeout_sec_))) return;
    bool closed = false;
    if (!process_request(stream, left == 1, closed, nullptr) || closed) return;
  }
}

}  // namespace uam::viewer
