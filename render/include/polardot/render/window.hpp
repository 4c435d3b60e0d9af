// SPDX-License-Identifier: Apache-2.0
// FrameWindow: frames shown live in an SDL2 window (Debian's libsdl2-dev),
// as Project F's Verilator + SDL benches do; polardot-shade --window.
// Without SDL2 at build time the constructor throws, naming the package.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "polardot/render/image.hpp"

namespace polardot::render {

class FrameWindow {
public:
    // Throws std::runtime_error when no display or no SDL2.
    FrameWindow(const std::string& title, int width, int height);
    ~FrameWindow();
    FrameWindow(const FrameWindow&) = delete;
    FrameWindow& operator=(const FrameWindow&) = delete;

    // Shows the frame (scaled to the window) and handles the window's events.
    void show(const RgbImage& frame);
    // Keeps the last frame on screen for `seconds` (for a screenshot).
    void hold(double seconds);
    // Frames shown per second since the first.
    double fps() const;
    bool closed() const { return closed_; }

private:
    struct Sdl;
    std::unique_ptr<Sdl> sdl_;
    int frames_ = 0;
    bool closed_ = false;
    std::chrono::steady_clock::time_point first_{};
};

}  // namespace polardot::render
