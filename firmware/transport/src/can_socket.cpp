#include <stiffis/transport/can_socket.h>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/errqueue.h>
#include <linux/net_tstamp.h>
#include <linux/sockios.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

namespace stiffis::transport {
namespace {

constexpr std::int64_t kRetryNow = std::numeric_limits<std::int64_t>::min();

std::int64_t to_ns(const timespec& ts) {
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 +
         static_cast<std::int64_t>(ts.tv_nsec);
}

bool is_link_gone(int err) {
  return err == ENETDOWN || err == ENODEV || err == ENXIO;
}

// Zero `ifr` and copy the (already length-checked, NUL-terminated) interface name into it.
void set_name(ifreq& ifr, const std::array<char, kMaxInterfaceName + 1>& name) {
  std::memset(&ifr, 0, sizeof ifr);
  static_assert(sizeof ifr.ifr_name >= kMaxInterfaceName + 1);
  std::memcpy(ifr.ifr_name, name.data(), name.size());
}

// Asks for a socket buffer of `bytes` (0: keep the kernel default). The FORCE variant (needs
// CAP_NET_ADMIN) may exceed net.core.[rw]mem_max; without the capability the plain option is
// capped there, which is reported through the effective size, not as a failure.
bool request_buffer(int fd, int force_option, int option, int bytes) {
  if (bytes <= 0) return true;
  if (::setsockopt(fd, SOL_SOCKET, force_option, &bytes, sizeof bytes) == 0) return true;
  return ::setsockopt(fd, SOL_SOCKET, option, &bytes, sizeof bytes) == 0;
}

// True when setsockopt failed because the kernel does not know the option at all: an emulator
// (qemu-user 7.2 refuses SOL_CAN_RAW and SO_RXQ_OVFL so); a kernel with CAN_RAW never does.
bool option_unknown(int rc) {
  return rc < 0 && errno == ENOPROTOOPT;
}

int socket_buffer_bytes(int fd, int option) {
  int bytes = 0;
  socklen_t length = sizeof bytes;
  return ::getsockopt(fd, SOL_SOCKET, option, &bytes, &length) == 0 ? bytes : 0;
}

// One receive slot: the frame (FD-sized, so that an FD frame is seen whole and refused) and the
// control buffer for its timestamp and drop-count messages.
struct ReceiveSlot {
  canfd_frame frame;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(scm_timestamping)) +
                                CMSG_SPACE(sizeof(std::uint32_t)) + CMSG_SPACE(sizeof(timespec))];
  iovec iov;

  void prepare(msghdr& msg) {
    iov = {&frame, sizeof frame};
    msg = msghdr{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
  }
};

}  // namespace

CanSocket::~CanSocket() {
  close();
}

OpenStatus CanSocket::open(std::string_view interface, const SocketOptions& options) {
  if (state_ != LinkState::kClosed) return OpenStatus::kAlreadyOpen;
  if (interface.empty() || interface.size() > static_cast<std::size_t>(kMaxInterfaceName)) {
    return OpenStatus::kBadName;
  }
  if (options.filter_count < 0 || options.filter_count > kMaxFilters)
    return OpenStatus::kBadOptions;
  for (int i = 0; i < options.filter_count; ++i) {
    if (options.filter_ids[static_cast<std::size_t>(i)] > CAN_SFF_MASK)
      return OpenStatus::kBadOptions;
  }
  options_ = options;
  name_ = {};
  std::memcpy(name_.data(), interface.data(), interface.size());

  int fd = -1;
  const int status = open_socket(fd);
  if (status != 0) return static_cast<OpenStatus>(status);
  fd_ = fd;
  state_ = LinkState::kUp;
  ++generation_;
  backoff_ns_ = options_.reopen_min_backoff_ns;
  receive_buffer_bytes_ = socket_buffer_bytes(fd, SO_RCVBUF);
  send_buffer_bytes_ = socket_buffer_bytes(fd, SO_SNDBUF);
  return OpenStatus::kOk;
}

// Creates, configures and binds a socket; returns 0 or an OpenStatus value (as int, so that the
// reopen path can share it). On failure nothing is left open.
int CanSocket::open_socket(int& out_fd) {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    last_errno_ = errno;
    return static_cast<int>(OpenStatus::kNoCanSupport);
  }
  auto fail = [&](OpenStatus s) {
    last_errno_ = errno;
    ::close(fd);
    return static_cast<int>(s);
  };

  ifreq ifr;
  set_name(ifr, name_);
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0) return fail(OpenStatus::kNoSuchInterface);
  const int ifindex = ifr.ifr_ifindex;
  set_name(ifr, name_);
  if (::ioctl(fd, SIOCGIFHWADDR, &ifr) < 0 || ifr.ifr_hwaddr.sa_family != ARPHRD_CAN) {
    errno = EPROTOTYPE;
    return fail(OpenStatus::kNotCanInterface);
  }

  // Exact-match standard-ID data frames: the mask includes the EFF and RTR flags, so extended
  // and remote frames with the same 11 bits never pass.
  std::array<can_filter, kMaxFilters> filters{};
  socklen_t filter_bytes = 0;
  if (options_.receive_all) {
    filters[0].can_id = 0;
    filters[0].can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG;
    filter_bytes = sizeof(can_filter);
  } else {
    for (int i = 0; i < options_.filter_count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      filters[k].can_id = options_.filter_ids[k];
      filters[k].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
    }
    filter_bytes = static_cast<socklen_t>(sizeof(can_filter) *
                                          static_cast<std::size_t>(options_.filter_count));
  }
  missing_options_ = 0;
  int rc = ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER,
                        filter_bytes != 0 ? filters.data() : nullptr, filter_bytes);
  if (option_unknown(rc)) {
    missing_options_ |= kMissingKernelFilter;
  } else if (rc < 0) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  const can_err_mask_t err_mask = options_.receive_errors ? CAN_ERR_MASK : 0;
  rc = ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
  if (option_unknown(rc)) {
    if (err_mask != 0) missing_options_ |= kMissingErrorFrames;  // the kernel's default is 0
  } else if (rc < 0) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  // Without the options, the kernel's defaults apply: loopback on, own frames off.
  const int loopback = options_.loopback ? 1 : 0;
  const int own = options_.receive_own ? 1 : 0;
  rc = ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_LOOPBACK, &loopback, sizeof loopback);
  if (rc < 0 && !(option_unknown(rc) && loopback == 1)) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  rc = ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own);
  if (rc < 0 && !(option_unknown(rc) && own == 0)) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  // FD frames are accepted by the socket only so that they can be seen, counted and refused
  // (with the option off the kernel drops them silently). Old kernels without it: fine.
  const int fd_frames = 1;
  (void)::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &fd_frames, sizeof fd_frames);

  const int one = 1;
  rc = ::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
  if (option_unknown(rc)) {
    missing_options_ |= kMissingOverflowCounts;
  } else if (rc < 0) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  if (!request_buffer(fd, SO_SNDBUFFORCE, SO_SNDBUF, options_.send_buffer_bytes) ||
      !request_buffer(fd, SO_RCVBUFFORCE, SO_RCVBUF, options_.receive_buffer_bytes)) {
    return fail(OpenStatus::kSocketOptionFailed);
  }
  // Kernel receive timestamps: SO_TIMESTAMPING (software, plus raw hardware where the driver
  // stamps), else SO_TIMESTAMPNS. Without either the frames still flow, unstamped.
  const int ts_flags = SOF_TIMESTAMPING_RX_SOFTWARE | SOF_TIMESTAMPING_SOFTWARE |
                       SOF_TIMESTAMPING_RX_HARDWARE | SOF_TIMESTAMPING_RAW_HARDWARE;
  if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPING, &ts_flags, sizeof ts_flags) == 0) {
    timestamps_ = true;
    timestamping_api_ = true;
  } else if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) == 0) {
    timestamps_ = true;
    timestamping_api_ = false;
  } else {
    timestamps_ = false;
  }

  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0) {
    return fail(is_link_gone(errno) ? OpenStatus::kNoSuchInterface : OpenStatus::kBindFailed);
  }
  out_fd = fd;
  return 0;
}

void CanSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = LinkState::kClosed;
}

void CanSocket::go_down(int err) {
  last_errno_ = err;
  if (state_ == LinkState::kUp) ++counters_.link_down_events;
  state_ = LinkState::kDown;
  next_retry_ns_ = kRetryNow;  // armed (now + backoff) by the next service()
  backoff_ns_ = options_.reopen_min_backoff_ns;
}

void CanSocket::note_overflow(std::uint32_t dropped_total) {
  // The kernel reports the socket's running drop total; count what is new since last time.
  counters_.rx_overflow_drops += dropped_total - last_overflow_total_;
  last_overflow_total_ = dropped_total;
}

void CanSocket::count_error_frame(std::uint32_t can_id) {
  ++counters_.rx_error_frames;
  if (can_id & CAN_ERR_TX_TIMEOUT) ++counters_.err_tx_timeout;
  if (can_id & CAN_ERR_LOSTARB) ++counters_.err_lost_arbitration;
  if (can_id & CAN_ERR_CRTL) ++counters_.err_controller;
  if (can_id & CAN_ERR_PROT) ++counters_.err_protocol;
  if (can_id & CAN_ERR_TRX) ++counters_.err_transceiver;
  if (can_id & CAN_ERR_ACK) ++counters_.err_no_ack;
  if (can_id & CAN_ERR_BUSOFF) ++counters_.err_bus_off;
  if (can_id & CAN_ERR_BUSERROR) ++counters_.err_bus_error;
  if (can_id & CAN_ERR_RESTARTED) ++counters_.err_restarted;
}

// The kernel's reading of the filters open_socket() asks for: (id & mask) == (filter & mask),
// the mask covering the EFF and RTR flags; error frames go by the error mask (0 without
// CAN_RAW_ERR_FILTER) and CAN FD frames are not delivered without CAN_RAW_FD_FRAMES.
bool CanSocket::passes_filter(std::uint32_t can_id) const {
  if ((can_id & CAN_ERR_FLAG) != 0) return false;
  if ((can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0) return false;
  if (options_.receive_all) return true;
  for (int i = 0; i < options_.filter_count; ++i) {
    if ((can_id & CAN_SFF_MASK) == options_.filter_ids[static_cast<std::size_t>(i)]) return true;
  }
  return false;
}

IoStatus CanSocket::receive(RxFrame& out) {
  if (state_ == LinkState::kClosed) return IoStatus::kClosed;
  if (state_ == LinkState::kDown) return IoStatus::kDown;
  ReceiveSlot slot;
  msghdr msg;
  slot.prepare(msg);
  ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0 && errno == EINTR) n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) return receive_failed(errno);
  return take(msg, slot.frame, n, out);
}

ReceiveBatch CanSocket::receive_batch(std::span<RxFrame> out) {
  ReceiveBatch result;
  if (state_ == LinkState::kClosed || state_ == LinkState::kDown) {
    result.status = state_ == LinkState::kClosed ? IoStatus::kClosed : IoStatus::kDown;
    return result;
  }
  const std::size_t asked = std::min(out.size(), kMaxBatchFrames);
  if (asked == 0) return result;
  std::array<ReceiveSlot, kMaxBatchFrames> slots;
  std::array<mmsghdr, kMaxBatchFrames> msgs;
  for (std::size_t k = 0; k < asked; ++k) {
    slots[k].prepare(msgs[k].msg_hdr);
    msgs[k].msg_len = 0;
  }
  int n = ::recvmmsg(fd_, msgs.data(), static_cast<unsigned>(asked), MSG_DONTWAIT, nullptr);
  if (n < 0 && errno == EINTR)
    n = ::recvmmsg(fd_, msgs.data(), static_cast<unsigned>(asked), MSG_DONTWAIT, nullptr);
  if (n < 0) {
    result.status = receive_failed(errno);
    result.drained = result.status == IoStatus::kWouldBlock;
    return result;
  }
  const auto taken = static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < taken; ++k) {
    const auto bytes = static_cast<ssize_t>(msgs[k].msg_len);
    if (take(msgs[k].msg_hdr, slots[k].frame, bytes, out[result.frames]) == IoStatus::kOk) {
      ++result.frames;
    }
  }
  result.consumed = taken;
  result.drained = taken < asked;
  return result;
}

IoStatus CanSocket::receive_failed(int err) {
  if (err == EAGAIN || err == EWOULDBLOCK || err == EINTR) return IoStatus::kWouldBlock;
  if (is_link_gone(err)) {
    go_down(err);
    return IoStatus::kDown;
  }
  last_errno_ = err;
  ++counters_.rx_errors;
  return IoStatus::kError;
}

IoStatus CanSocket::take(msghdr& msg, const canfd_frame& frame, ssize_t n, RxFrame& out) {
  std::int64_t software_ns = 0;
  std::int64_t hardware_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPING) {
      scm_timestamping ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      software_ns = to_ns(ts.ts[0]);
      hardware_ns = to_ns(ts.ts[2]);
    } else if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      software_ns = to_ns(ts);
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      note_overflow(dropped);
    }
  }

  // The kernel filter's job, where it could not be installed: what it would have kept out
  // never arrived, so it is not counted either.
  if ((missing_options_ & kMissingKernelFilter) != 0 && n >= static_cast<ssize_t>(CAN_MTU) &&
      !passes_filter(frame.can_id)) {
    return IoStatus::kRejected;
  }
  if ((msg.msg_flags & MSG_TRUNC) != 0) {
    ++counters_.rx_rejected_other;
    return IoStatus::kRejected;
  }
  if (n == static_cast<ssize_t>(CANFD_MTU)) {
    ++counters_.rx_rejected_fd;
    return IoStatus::kRejected;
  }
  if (n != static_cast<ssize_t>(CAN_MTU)) {
    ++counters_.rx_rejected_other;
    return IoStatus::kRejected;
  }
  if ((frame.can_id & CAN_ERR_FLAG) != 0) {
    count_error_frame(frame.can_id);
    return IoStatus::kErrorFrame;
  }
  if ((frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0 || frame.len > CAN_MAX_DLEN) {
    ++counters_.rx_rejected_other;
    return IoStatus::kRejected;
  }
  out.frame.id = static_cast<std::uint16_t>(frame.can_id & CAN_SFF_MASK);
  out.frame.dlc = frame.len;
  out.frame.data = {};
  std::memcpy(out.frame.data.data(), frame.data, frame.len);
  out.kernel_time_ns = software_ns;
  out.hardware_time_ns = hardware_ns;
  ++counters_.rx_frames;
  return IoStatus::kOk;
}

IoStatus CanSocket::send(const canproto::Frame& frame) {
  if (state_ == LinkState::kClosed) return IoStatus::kClosed;
  if (state_ == LinkState::kDown) {
    ++counters_.tx_while_down;
    return IoStatus::kDown;
  }
  if (frame.id > CAN_SFF_MASK || frame.dlc > CAN_MAX_DLEN) {
    last_errno_ = EINVAL;
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  can_frame cf{};
  cf.can_id = frame.id;
  cf.len = frame.dlc;
  std::memcpy(cf.data, frame.data.data(), frame.dlc);
  ssize_t n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
  if (n < 0 && errno == EINTR) n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
  if (n < 0) {
    const int err = errno;
    last_errno_ = err;
    if (err == ENOBUFS || err == EAGAIN || err == EWOULDBLOCK) {
      ++counters_.tx_queue_full;
      return IoStatus::kWouldBlock;
    }
    if (is_link_gone(err)) {
      go_down(err);
      ++counters_.tx_while_down;
      return IoStatus::kDown;
    }
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  if (n != static_cast<ssize_t>(sizeof cf)) {
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  ++counters_.tx_frames;
  return IoStatus::kOk;
}

BatchResult CanSocket::send_batch(std::span<const canproto::Frame> frames) {
  BatchResult result;
  if (state_ == LinkState::kClosed) {
    result.status = IoStatus::kClosed;
    return result;
  }
  if (state_ == LinkState::kDown) {
    counters_.tx_while_down += static_cast<std::uint32_t>(frames.size());
    result.status = IoStatus::kDown;
    return result;
  }
  for (const canproto::Frame& frame : frames) {
    if (frame.id > CAN_SFF_MASK || frame.dlc > CAN_MAX_DLEN) {
      last_errno_ = EINVAL;
      counters_.tx_errors += static_cast<std::uint32_t>(frames.size());
      result.status = IoStatus::kError;
      return result;
    }
  }
  std::array<can_frame, kMaxBatchFrames> cf{};
  std::array<iovec, kMaxBatchFrames> iov{};
  std::array<mmsghdr, kMaxBatchFrames> msgs{};
  std::size_t done = 0;
  bool retried_eintr = false;
  // Bounded: every pass queues at least one frame or ends the call (one EINTR retry allowed).
  while (done < frames.size()) {
    const std::size_t count = std::min(kMaxBatchFrames, frames.size() - done);
    for (std::size_t k = 0; k < count; ++k) {
      const canproto::Frame& frame = frames[done + k];
      cf[k] = can_frame{};
      cf[k].can_id = frame.id;
      cf[k].len = frame.dlc;
      std::memcpy(cf[k].data, frame.data.data(), frame.dlc);
      iov[k] = {&cf[k], sizeof(can_frame)};
      msgs[k] = mmsghdr{};
      msgs[k].msg_hdr.msg_iov = &iov[k];
      msgs[k].msg_hdr.msg_iovlen = 1;
    }
    const int n = ::sendmmsg(fd_, msgs.data(), static_cast<unsigned>(count), MSG_DONTWAIT);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      counters_.tx_frames += static_cast<std::uint32_t>(n);
      continue;  // a short count: the next call reports why the rest was refused
    }
    const int err = n < 0 ? errno : EIO;
    if (err == EINTR && !retried_eintr) {
      retried_eintr = true;
      continue;
    }
    last_errno_ = err;
    const auto rest = static_cast<std::uint32_t>(frames.size() - done);
    if (err == ENOBUFS || err == EAGAIN || err == EWOULDBLOCK) {
      counters_.tx_queue_full += rest;
      result.status = IoStatus::kWouldBlock;
    } else if (is_link_gone(err)) {
      go_down(err);
      counters_.tx_while_down += rest;
      result.status = IoStatus::kDown;
    } else {
      counters_.tx_errors += rest;
      result.status = IoStatus::kError;
    }
    break;
  }
  result.queued = done;
  return result;
}

void CanSocket::service(std::int64_t now_ns, int poll_revents) {
  if (state_ == LinkState::kClosed) return;
  if (state_ == LinkState::kUp) {
    // A link that went down while no I/O happened shows as a pending socket error (POLLERR).
    // The caller's own poll() result saves a syscall per wake-up when it has one.
    pollfd p{fd_, 0, 0};
    if (poll_revents == kReventsUnknown) {
      if (::poll(&p, 1, 0) <= 0) p.revents = 0;
    } else {
      p.revents = static_cast<short>(poll_revents);
    }
    if ((p.revents & POLLERR) != 0) {
      int err = 0;
      socklen_t len = sizeof err;
      if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && is_link_gone(err)) {
        go_down(err);
      }
    }
    if (state_ == LinkState::kUp) return;
  }
  if (next_retry_ns_ == kRetryNow) next_retry_ns_ = now_ns + backoff_ns_;
  if (now_ns < next_retry_ns_) return;

  // Due: is the interface there and up? (ioctl on our own descriptor, no new socket needed.)
  auto back_off = [&] {
    backoff_ns_ = backoff_ns_ * 2 > options_.reopen_max_backoff_ns ? options_.reopen_max_backoff_ns
                                                                   : backoff_ns_ * 2;
    next_retry_ns_ = now_ns + backoff_ns_;
  };
  ifreq ifr;
  set_name(ifr, name_);
  if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) < 0 || (ifr.ifr_flags & IFF_UP) == 0) {
    back_off();
    return;
  }
  ++counters_.reopen_attempts;
  int fresh = -1;
  if (open_socket(fresh) != 0) {
    back_off();
    return;
  }
  // Same descriptor number, new socket: poll() sets built on fd() stay valid.
  if (::dup3(fresh, fd_, O_CLOEXEC) < 0) {
    last_errno_ = errno;
    ::close(fresh);
    back_off();
    return;
  }
  ::close(fresh);
  last_overflow_total_ = 0;  // the new socket's drop total starts at zero
  receive_buffer_bytes_ = socket_buffer_bytes(fd_, SO_RCVBUF);
  send_buffer_bytes_ = socket_buffer_bytes(fd_, SO_SNDBUF);
  state_ = LinkState::kUp;
  ++generation_;
  ++counters_.reopens;
  backoff_ns_ = options_.reopen_min_backoff_ns;
}

const char* to_string(OpenStatus status) {
  switch (status) {
    case OpenStatus::kOk:
      return "ok";
    case OpenStatus::kBadName:
      return "bad interface name";
    case OpenStatus::kBadOptions:
      return "bad socket options";
    case OpenStatus::kNoCanSupport:
      return "kernel has no SocketCAN (AF_CAN) support";
    case OpenStatus::kNoSuchInterface:
      return "no such interface";
    case OpenStatus::kNotCanInterface:
      return "not a CAN interface";
    case OpenStatus::kSocketOptionFailed:
      return "setsockopt failed";
    case OpenStatus::kBindFailed:
      return "bind failed";
    case OpenStatus::kAlreadyOpen:
      return "already open";
  }
  return "?";
}

const char* to_string(IoStatus status) {
  switch (status) {
    case IoStatus::kOk:
      return "ok";
    case IoStatus::kWouldBlock:
      return "would block";
    case IoStatus::kDown:
      return "interface down";
    case IoStatus::kRejected:
      return "frame rejected";
    case IoStatus::kErrorFrame:
      return "error frame";
    case IoStatus::kError:
      return "error";
    case IoStatus::kClosed:
      return "closed";
  }
  return "?";
}

const char* to_string(LinkState state) {
  switch (state) {
    case LinkState::kClosed:
      return "closed";
    case LinkState::kUp:
      return "up";
    case LinkState::kDown:
      return "down";
  }
  return "?";
}

}  // namespace stiffis::transport
