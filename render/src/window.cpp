// SPDX-License-Identifier: Apache-2.0
#include "polardot/render/window.hpp"

#include <stdexcept>
#include <thread>

#if POLARDOT_HAVE_SDL2
#include <SDL2/SDL.h>
#endif

namespace polardot::render {

#if POLARDOT_HAVE_SDL2

struct FrameWindow::Sdl {
    SDL_Window* window = nullptr;
    SDL_Renderer* renderer = nullptr;
    SDL_Texture* texture = nullptr;
    int width = 0, height = 0;
    ~Sdl() {
        if (texture) SDL_DestroyTexture(texture);
        if (renderer) SDL_DestroyRenderer(renderer);
        if (window) SDL_DestroyWindow(window);
        SDL_Quit();
    }
};

FrameWindow::FrameWindow(const std::string& title, int width, int height)
    : sdl_(std::make_unique<Sdl>()) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0)
        throw std::runtime_error(std::string("--window: SDL cannot start: ") + SDL_GetError());
    sdl_->width = width;
    sdl_->height = height;
    sdl_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                    width, height, SDL_WINDOW_SHOWN);
    if (!sdl_->window)
        throw std::runtime_error(std::string("--window: no window: ") + SDL_GetError());
    sdl_->renderer = SDL_CreateRenderer(sdl_->window, -1, SDL_RENDERER_SOFTWARE);
    if (!sdl_->renderer)
        throw std::runtime_error(std::string("--window: no renderer: ") + SDL_GetError());
    sdl_->texture = SDL_CreateTexture(sdl_->renderer, SDL_PIXELFORMAT_RGB24,
                                      SDL_TEXTUREACCESS_STREAMING, width, height);
    if (!sdl_->texture)
        throw std::runtime_error(std::string("--window: no texture: ") + SDL_GetError());
}

FrameWindow::~FrameWindow() = default;

void FrameWindow::show(const RgbImage& frame) {
    if (frames_++ == 0) first_ = std::chrono::steady_clock::now();
    SDL_UpdateTexture(sdl_->texture, nullptr, frame.rgb.data(), frame.width * 3);
    SDL_RenderClear(sdl_->renderer);
    SDL_RenderCopy(sdl_->renderer, sdl_->texture, nullptr, nullptr);
    SDL_RenderPresent(sdl_->renderer);
    SDL_Event e;
    while (SDL_PollEvent(&e))
        if (e.type == SDL_QUIT) closed_ = true;
}

void FrameWindow::hold(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!closed_ && std::chrono::steady_clock::now() < end) {
        SDL_RenderPresent(sdl_->renderer);
        SDL_Event e;
        while (SDL_PollEvent(&e))
            if (e.type == SDL_QUIT) closed_ = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

#else

struct FrameWindow::Sdl {};

FrameWindow::FrameWindow(const std::string&, int, int) {
    throw std::runtime_error("--window: built without SDL2 (Debian's libsdl2-dev)");
}
FrameWindow::~FrameWindow() = default;
void FrameWindow::show(const RgbImage&) {}
void FrameWindow::hold(double) {}

#endif

double FrameWindow::fps() const {
    if (frames_ < 2) return 0.0;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - first_).count();
    return s > 0 ? (frames_ - 1) / s : 0.0;
}

}  // namespace polardot::render
