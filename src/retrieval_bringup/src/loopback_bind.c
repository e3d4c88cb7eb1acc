/* LD_PRELOAD library: every listening socket bound to "any address" (0.0.0.0 or ::) is bound to the
 * loopback address instead (127.0.0.1, ::1). ROS_HOSTNAME=localhost puts the master, rospy and
 * roscpp's TCPROS servers on loopback, but roscpp's XML-RPC server (xmlrpcpp) always binds every
 * interface, so any host on the network could call a node's API (shutdown, publisherUpdate: point
 * it at a publisher of its own). The launch scripts preload this unless the user asks for a network
 * address (--host). Only the address changes; the port and every other bind pass through untouched. */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <dlfcn.h>
#include <netinet/in.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*BindFunction)(int, const struct sockaddr*, socklen_t);

int bind(int fd, const struct sockaddr* address, socklen_t length) {
  static BindFunction real_bind = NULL;
  if (real_bind == NULL) real_bind = (BindFunction)dlsym(RTLD_NEXT, "bind");
  if (address != NULL && address->sa_family == AF_INET && length >= sizeof(struct sockaddr_in)) {
    struct sockaddr_in v4;
    memcpy(&v4, address, sizeof(v4));
    if (v4.sin_addr.s_addr == htonl(INADDR_ANY)) {
      v4.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      return real_bind(fd, (const struct sockaddr*)&v4, sizeof(v4));
    }
  } else if (address != NULL && address->sa_family == AF_INET6 && length >= sizeof(struct sockaddr_in6)) {
    struct sockaddr_in6 v6;
    memcpy(&v6, address, sizeof(v6));
    if (memcmp(&v6.sin6_addr, &in6addr_any, sizeof(in6addr_any)) == 0) {
      v6.sin6_addr = in6addr_loopback;
      return real_bind(fd, (const struct sockaddr*)&v6, sizeof(v6));
    }
  }
  return real_bind(fd, address, length);
}
