// SPDX-License-Identifier: Apache-2.0
#include "board/pty_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace polardot::sim {

namespace {
std::runtime_error system_error(const std::string& what) {
    return std::runtime_error(what + ": " + std::strerror(errno));
}
}  // namespace

PtyLink::PtyLink() {
    char name[256] = {};
    if (openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw system_error("openpty");
    slave_path_ = name;
    termios raw{};
    if (tcgetattr(slave_, &raw) != 0) throw system_error("tcgetattr " + slave_path_);
    cfmakeraw(&raw);
    if (tcsetattr(slave_, TCSANOW, &raw) != 0) throw system_error("tcsetattr " + slave_path_);
    const int flags = fcntl(master_, F_GETFL);
    if (flags < 0 || fcntl(master_, F_SETFL, flags | O_NONBLOCK) != 0) {
        throw system_error("fcntl O_NONBLOCK");
    }
}

PtyLink::~PtyLink() {
    if (master_ >= 0) close(master_);
    if (slave_ >= 0) close(slave_);
}

std::size_t PtyLink::read_some(std::vector<std::uint8_t>& into, std::size_t max) {
    std::uint8_t buf[512];
    const std::size_t want = max < sizeof buf ? max : sizeof buf;
    const ssize_t n = read(master_, buf, want);
    if (n <= 0) return 0;  // EAGAIN: nothing now (the slave is held open: no hang-up)
    into.insert(into.end(), buf, buf + n);
    return static_cast<std::size_t>(n);
}

bool PtyLink::write_some(std::vector<std::uint8_t>& pending) {
    if (pending.empty()) return true;
    const ssize_t n = write(master_, pending.data(), pending.size());
    if (n <= 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK) return false;
        throw system_error("write to the pty");
    }
    pending.erase(pending.begin(), pending.begin() + n);
    return true;
}

void PtyLink::wait_readable(int ms) const {
    pollfd p{master_, POLLIN, 0};
    poll(&p, 1, ms);
}

}  // namespace polardot::sim
