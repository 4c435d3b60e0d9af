// SPDX-License-Identifier: Apache-2.0
// PtyLink: a pseudo-terminal whose slave side is the "serial port" a host
// tool opens (polardot-uart --device), and whose master side
// polardot-board-sim reads and writes without blocking.
//
// The slave is set to raw mode and kept open here, so that a host closing
// and reopening it never hangs up the master.  A pty carries bytes at any
// speed and ignores the baud rate and CRTSCTS; the board's clocks per bit
// and its RTS/CTS are modelled by polardot-board-sim itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace polardot::sim {

class PtyLink {
public:
    PtyLink();  // throws std::runtime_error
    ~PtyLink();
    PtyLink(const PtyLink&) = delete;
    PtyLink& operator=(const PtyLink&) = delete;

    const std::string& slave_path() const { return slave_path_; }

    // Appends up to max bytes the host wrote; returns how many (0: none now).
    std::size_t read_some(std::vector<std::uint8_t>& into, std::size_t max);
    // Writes what it can of pending from its front, removing what was
    // written; returns false when the pty took nothing (its buffer is full:
    // the host is not reading).
    bool write_some(std::vector<std::uint8_t>& pending);
    // Waits up to ms milliseconds for the host to write.
    void wait_readable(int ms) const;

private:
    int master_ = -1;
    int slave_ = -1;
    std::string slave_path_;
};

}  // namespace polardot::sim
