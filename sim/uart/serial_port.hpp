// SPDX-License-Identifier: Apache-2.0
// A serial port through termios for polardot-uart: raw mode (cfmakeraw),
// 8N1, CLOCAL, the rate as one of Linux's Bxxx constants, RTS/CTS flow
// control when asked for, non-blocking reads and writes and poll().  Every
// error message names the device.
#pragma once

#include <termios.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace polardot::uart {

// An open that failed, or a device that went away or fails: the message
// names the device ("cannot open /dev/ttyUSB1: No such file or directory").
class SerialError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Flow { none, rtscts };

// The Bxxx constant of a rate in bits per second, or none when termios
// has no constant for it.
std::optional<speed_t> baud_constant(unsigned long rate);
// "50, 75, 110, ..., 4000000": every rate baud_constant() knows.
std::string baud_rates();

// What poll() saw.
struct PortEvents {
    bool readable = false;
    bool writable = false;
    bool hangup = false;  // POLLHUP or POLLERR
};

class SerialPort {
public:
    // Opens the device (O_NOCTTY, non-blocking) and sets it up; throws
    // SerialError when it cannot be opened or is not a terminal.  Bytes
    // the device sent before are dropped (tcflush).
    SerialPort(const std::string& path, unsigned long baud, Flow flow);
    ~SerialPort();
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    const std::string& path() const { return path_; }

    // Waits at most timeout_ms (-1: for ever) for a byte to read or, with
    // want_write, room to write; a signal ends the wait early.
    PortEvents wait(bool want_write, int timeout_ms) const;
    // The bytes there are, up to `size`, without waiting: 0 when none;
    // throws SerialError when the device has gone (read returns 0 or EIO).
    std::size_t read_some(std::uint8_t* data, std::size_t size);
    // As many bytes as the device takes now (0 when it takes none);
    // throws SerialError when the device has gone.
    std::size_t write_some(const std::uint8_t* data, std::size_t size);

private:
    std::string path_;
    int fd_ = -1;
};

}  // namespace polardot::uart
