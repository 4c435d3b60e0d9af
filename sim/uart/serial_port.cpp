// SPDX-License-Identifier: Apache-2.0
// The serial port of polardot-uart: termios set-up, poll, reads and writes.
#include "uart/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace polardot::uart {

namespace {

// Every rate Linux's termios has a constant for (bits/termios-baud.h).
constexpr std::pair<unsigned long, speed_t> kRates[] = {
    {50, B50},           {75, B75},           {110, B110},         {134, B134},
    {150, B150},         {200, B200},         {300, B300},         {600, B600},
    {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
};

std::string reason(int err) {
    return std::strerror(err);
}

// The device has gone: a read of 0 bytes, EIO, or a hang-up.
SerialError gone(const std::string& path, const std::string& how) {
    return SerialError(path + ": the device disconnected (" + how + ")");
}

void configure(int fd, const std::string& path, speed_t speed, Flow flow) {
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        throw SerialError(path + ": not a serial port (tcgetattr: " + reason(errno) + ")");
    }
    ::cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    if (flow == Flow::rtscts) tio.c_cflag |= CRTSCTS;
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) {
        throw SerialError(path + ": cannot set the rate (" + reason(errno) + ")");
    }
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        throw SerialError(path + ": cannot set up the port (tcsetattr: " + reason(errno) + ")");
    }
    ::tcflush(fd, TCIOFLUSH);  // what the device sent before this run
}

}  // namespace

std::optional<speed_t> baud_constant(unsigned long rate) {
    for (const auto& [bits_per_second, constant] : kRates) {
        if (bits_per_second == rate) return constant;
    }
    return std::nullopt;
}

std::string baud_rates() {
    std::string list;
    for (const auto& rate : kRates) {
        if (!list.empty()) list += ", ";
        list += std::to_string(rate.first);
    }
    return list;
}

SerialPort::SerialPort(const std::string& path, unsigned long baud, Flow flow) : path_(path) {
    const std::optional<speed_t> speed = baud_constant(baud);
    if (!speed) throw SerialError(path + ": no termios rate " + std::to_string(baud));
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw SerialError("cannot open " + path + ": " + reason(errno));
    try {
        configure(fd_, path, *speed, flow);
    } catch (...) {
        ::close(fd_);
        throw;
    }
}

SerialPort::~SerialPort() {
    if (fd_ < 0) return;
    // Unsent bytes are dropped: a close that waits for them could hang on
    // a port whose CTS stays low.
    ::tcflush(fd_, TCOFLUSH);
    ::close(fd_);
}

PortEvents SerialPort::wait(bool want_write, int timeout_ms) const {
    pollfd p{fd_, static_cast<short>(POLLIN | (want_write ? POLLOUT : 0)), 0};
    PortEvents e;
    const int n = ::poll(&p, 1, timeout_ms);
    if (n <= 0) return e;  // timeout, or a signal (EINTR): the caller looks again
    e.readable = (p.revents & POLLIN) != 0;
    e.writable = (p.revents & POLLOUT) != 0;
    e.hangup = (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
    return e;
}

std::size_t SerialPort::read_some(std::uint8_t* data, std::size_t size) {
    for (;;) {
        const ssize_t n = ::read(fd_, data, size);
        if (n > 0) return static_cast<std::size_t>(n);
        if (n == 0) throw gone(path_, "read returned end of file");
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
        throw gone(path_, "read: " + reason(errno));
    }
}

std::size_t SerialPort::write_some(const std::uint8_t* data, std::size_t size) {
    for (;;) {
        const ssize_t n = ::write(fd_, data, size);
        if (n >= 0) return static_cast<std::size_t>(n);
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
        throw gone(path_, "write: " + reason(errno));
    }
}

}  // namespace polardot::uart
