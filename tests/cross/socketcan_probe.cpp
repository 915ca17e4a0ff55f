// socketcan_probe INTERFACE: makes, one by one, every SocketCAN call stiffis-firmware makes
// (firmware/transport/src/can_socket.cpp) and prints one line per call: its name, "ok" or the
// errno's name, and what came back. It goes on after a failure, so one run lists everything an
// emulator (qemu-user) does not carry. Then it sends three frames from a second socket and
// receives them with recvmsg and recvmmsg, checking the bytes, the filter (one frame of an ID
// outside it) and each control message (level, type, length; a timestamp within 10 s of
// CLOCK_REALTIME). Exit 0 when every call the firmware needs worked, 1 otherwise.
//
// A test tool for tests/cross/vcan-qemu-user, built for the target by its cross g++ and run
// under qemu-user and natively in the same vcan guest, so the two outputs can be compared line
// for line. Not part of the firmware.
#include <linux/can.h>
#include <linux/can/raw.h>
#include <linux/net_tstamp.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace {

int g_failed = 0;

// Prints NAME: ok / errno; counts a failure when `required`.
bool report(const char* name, int rc, bool required, const char* detail = "") {
  if (rc >= 0) {
    std::printf("%-40s ok%s%s\n", name, detail[0] != '\0' ? "  " : "", detail);
    return true;
  }
  std::printf("%-40s FAILED: %s (errno %d)%s\n", name, strerrorname_np(errno), errno,
              required ? "" : "  [optional for the firmware]");
  if (required) ++g_failed;
  return false;
}

int set_int(int fd, int level, int option, int value) {
  return ::setsockopt(fd, level, option, &value, sizeof value);
}

std::int64_t realtime_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

// Prints each control message of `msg`; returns how many timestamps were within 10 s of now.
int print_control(const msghdr& msg, const char* how) {
  int sane = 0;
  const std::int64_t now = realtime_ns();
  for (const cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr;
       c = CMSG_NXTHDR(const_cast<msghdr*>(&msg), const_cast<cmsghdr*>(c))) {
    std::int64_t stamp = 0;
    const char* kind = "other";
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPING) {
      kind = "SCM_TIMESTAMPING";
      timespec ts[3];
      std::memcpy(ts, CMSG_DATA(c), sizeof ts);
      stamp = std::int64_t{ts[0].tv_sec} * 1'000'000'000 + ts[0].tv_nsec;
    } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
      kind = "SCM_TIMESTAMPNS";
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      stamp = std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
    } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
      kind = "SO_RXQ_OVFL";
    }
    const bool plausible = stamp != 0 && stamp <= now && now - stamp < 10'000'000'000;
    if (plausible) ++sane;
    std::printf("  %s cmsg level %d type %d (%s) len %zu%s%s\n", how, c->cmsg_level, c->cmsg_type,
                kind, static_cast<std::size_t>(c->cmsg_len),
                stamp != 0 ? (plausible ? ", timestamp plausible" : ", timestamp IMPLAUSIBLE") : "",
                (msg.msg_flags & MSG_CTRUNC) != 0 ? ", MSG_CTRUNC" : "");
  }
  return sane;
}

struct Slot {
  can_frame frame{};
  alignas(cmsghdr) char control[256]{};
  iovec iov{};
  void prepare(msghdr& msg) {
    iov = {&frame, sizeof frame};
    msg = {nullptr, 0, &iov, 1, control, sizeof control, 0};
  }
};

bool frame_is(const can_frame& f, canid_t id, std::uint8_t first) {
  return f.can_id == id && f.len == 8 && f.data[0] == first && f.data[7] == 0xA5;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::strlen(argv[1]) >= IFNAMSIZ) {
    std::fprintf(stderr, "usage: socketcan_probe INTERFACE\n");
    return 2;
  }
  const char* name = argv[1];
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (!report("socket(PF_CAN, SOCK_RAW|NONBLOCK|CLOEXEC)", fd, true)) return 1;
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, name, IFNAMSIZ - 1);
  report("ioctl(SIOCGIFINDEX)", ::ioctl(fd, SIOCGIFINDEX, &ifr), true);
  const int ifindex = ifr.ifr_ifindex;
  char detail[96];
  std::snprintf(detail, sizeof detail, "ifindex %d", ifindex);
  std::printf("%-40s %s\n", "", detail);
  ifr = ifreq{};
  std::strncpy(ifr.ifr_name, name, IFNAMSIZ - 1);
  const int hw = ::ioctl(fd, SIOCGIFHWADDR, &ifr);
  std::snprintf(detail, sizeof detail, "sa_family %d (ARPHRD_CAN %d)", ifr.ifr_hwaddr.sa_family,
                ARPHRD_CAN);
  report("ioctl(SIOCGIFHWADDR)", hw, true, detail);
  ifr = ifreq{};
  std::strncpy(ifr.ifr_name, name, IFNAMSIZ - 1);
  const int flags = ::ioctl(fd, SIOCGIFFLAGS, &ifr);
  std::snprintf(detail, sizeof detail, "IFF_UP %d", (ifr.ifr_flags & IFF_UP) != 0 ? 1 : 0);
  report("ioctl(SIOCGIFFLAGS)", flags, true, detail);

  // The firmware's input filter: exact standard-ID data frames (here 0x110 and 0x111).
  can_filter filters[2]{};
  for (int i = 0; i < 2; ++i) {
    filters[i].can_id = static_cast<canid_t>(0x110 + i);
    filters[i].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  const bool filtered =
      report("setsockopt(SOL_CAN_RAW, CAN_RAW_FILTER)",
             ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, sizeof filters), true);
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  report("setsockopt(SOL_CAN_RAW, CAN_RAW_ERR_FILTER)",
         ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask), true);
  report("setsockopt(SOL_CAN_RAW, CAN_RAW_LOOPBACK)", set_int(fd, SOL_CAN_RAW, CAN_RAW_LOOPBACK, 1),
         true);
  report("setsockopt(SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS)",
         set_int(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, 0), true);
  report("setsockopt(SOL_CAN_RAW, CAN_RAW_FD_FRAMES)",
         set_int(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, 1), false);
  report("setsockopt(SO_RXQ_OVFL)", set_int(fd, SOL_SOCKET, SO_RXQ_OVFL, 1), true);
  report("setsockopt(SO_SNDBUFFORCE)", set_int(fd, SOL_SOCKET, SO_SNDBUFFORCE, 65536), false);
  report("setsockopt(SO_SNDBUF)", set_int(fd, SOL_SOCKET, SO_SNDBUF, 65536), true);
  report("setsockopt(SO_RCVBUFFORCE)", set_int(fd, SOL_SOCKET, SO_RCVBUFFORCE, 1 << 20), false);
  report("setsockopt(SO_RCVBUF)", set_int(fd, SOL_SOCKET, SO_RCVBUF, 1 << 20), true);
  int bytes = 0;
  socklen_t length = sizeof bytes;
  const int got = ::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, &length);
  std::snprintf(detail, sizeof detail, "%d bytes", bytes);
  report("getsockopt(SO_RCVBUF)", got, true, detail);
  const int stamping = SOF_TIMESTAMPING_RX_SOFTWARE | SOF_TIMESTAMPING_SOFTWARE |
                       SOF_TIMESTAMPING_RX_HARDWARE | SOF_TIMESTAMPING_RAW_HARDWARE;
  const bool with_stamping = report("setsockopt(SO_TIMESTAMPING)",
                                    set_int(fd, SOL_SOCKET, SO_TIMESTAMPING, stamping), false);
  bool with_ns = false;
  if (!with_stamping) {
    with_ns = report("setsockopt(SO_TIMESTAMPNS) (the fallback)",
                     set_int(fd, SOL_SOCKET, SO_TIMESTAMPNS, 1), false);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  report("bind(sockaddr_can)", ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr),
         true);
  int err = 0;
  length = sizeof err;
  report("getsockopt(SO_ERROR)", ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &length), true);

  // A second socket sends 0x110 (in the filter), 0x123 (not), 0x111 (in): sendmsg, write,
  // then sendmmsg, as the simulator and the firmware do.
  const int tx = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  report("socket (sender)", tx, true);
  report("bind (sender)", ::bind(tx, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), true);
  can_frame out[3]{};
  const canid_t ids[3] = {0x110, 0x123, 0x111};
  for (int i = 0; i < 3; ++i) {
    out[i].can_id = ids[i];
    out[i].len = 8;
    for (int b = 0; b < 8; ++b) out[i].data[b] = static_cast<std::uint8_t>(0x10 * (i + 1) + b);
    out[i].data[7] = 0xA5;
  }
  iovec iov{&out[0], sizeof out[0]};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  report("sendmsg (1 frame)", static_cast<int>(::sendmsg(tx, &msg, MSG_DONTWAIT)), true);
  report("write (1 frame)", static_cast<int>(::write(tx, &out[1], sizeof out[1])), true);
  iovec iovs[1]{{&out[2], sizeof out[2]}};
  mmsghdr mm[1]{};
  mm[0].msg_hdr.msg_iov = iovs;
  mm[0].msg_hdr.msg_iovlen = 1;
  const int sent = ::sendmmsg(tx, mm, 1, MSG_DONTWAIT);
  std::snprintf(detail, sizeof detail, "%d sent", sent);
  report("sendmmsg (1 frame)", sent, true, detail);
  pollfd pfd{fd, POLLIN, 0};
  report("poll(POLLIN)", ::poll(&pfd, 1, 2000), true);

  // recvmsg for the first frame, recvmmsg for what is left (the filter should leave 0x111 only).
  Slot first;
  first.prepare(msg);
  const int n1 = static_cast<int>(::recvmsg(fd, &msg, MSG_DONTWAIT));
  std::snprintf(detail, sizeof detail, "%d bytes, id 0x%03X%s", n1, first.frame.can_id,
                frame_is(first.frame, 0x110, 0x10) ? ", bytes as sent" : ", NOT the frame sent");
  report("recvmsg", n1, true, detail);
  int stamps = n1 > 0 ? print_control(msg, "recvmsg") : 0;
  Slot rest[4];
  mmsghdr in[4]{};
  for (int i = 0; i < 4; ++i) rest[i].prepare(in[i].msg_hdr);
  ::poll(&pfd, 1, 500);
  const int n2 = ::recvmmsg(fd, in, 4, MSG_DONTWAIT, nullptr);
  std::snprintf(detail, sizeof detail, "%d frames", n2);
  report("recvmmsg", n2, true, detail);
  bool filter_held = n2 == 1;
  for (int i = 0; i < n2; ++i) {
    std::printf("  recvmmsg frame %d: %u bytes, id 0x%03X\n", i, in[i].msg_len,
                rest[i].frame.can_id);
    if (rest[i].frame.can_id == 0x123) filter_held = false;
    stamps += print_control(in[i].msg_hdr, "recvmmsg");
  }
  if (n2 >= 1 && !frame_is(rest[0].frame, 0x111, 0x30)) filter_held = false;
  std::printf("%-40s %s\n", "kernel filter (0x123 kept out)",
              filtered ? (filter_held ? "ok" : "FAILED: a frame outside the filter arrived")
                       : "not installed");
  if (filtered && !filter_held) ++g_failed;
  std::printf("%-40s %s (%d plausible)\n", "receive timestamps",
              with_stamping ? "SO_TIMESTAMPING" : (with_ns ? "SO_TIMESTAMPNS" : "none"), stamps);
  ::close(tx);
  ::close(fd);
  std::printf("probe: %d required call(s) failed\n", g_failed);
  return g_failed == 0 ? 0 : 1;
}
