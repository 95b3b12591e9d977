// Free TCP ports on 127.0.0.1 for tests that start servers, and whether a
// server listens.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace neuroaction::testing {

// True when a TCP listener could bind 127.0.0.1:port right now.
inline bool PortIsFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return free;
}

// True when something accepts TCP connections at ip:port now (a server
// that listens), within a second.
inline bool Accepts(const std::string& ip, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  timeval timeout{};
  timeout.tv_sec = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof(timeout));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  const bool connected = ::inet_pton(AF_INET, ip.c_str(), &address.sin_addr) == 1 &&
                         ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return connected;
}

// The first of `count` consecutive free ports, searched from a start that
// differs between processes (so that tests running at once rarely collide);
// 0 if none is found.
inline int FreePortRange(int count) {
  const int start = 20000 + static_cast<int>(::getpid() % 2000) * 10;
  for (int base = start; base + count < 60000; base += count) {
    bool free = true;
    for (int port = base; port < base + count && free; ++port) free = PortIsFree(port);
    if (free) return base;
  }
  return 0;
}

}  // namespace neuroaction::testing
