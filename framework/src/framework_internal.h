// framework_internal.h - state shared by the headless framework's sources:
// the settings main() parsed, the one window, the fatal-error flag main()
// turns into a non-zero exit, the quit request, the last media file not found.
#pragma once

#include "dx8_win32.h"

#include <string>

namespace d3dx_compat_framework {

struct Settings {
    unsigned frames = 1;
    bool frames_given = false; // --frames was on the command line
    float fixed_step = 1.0f / 60.0f;
    unsigned width = 0, height = 0; // 0: the program's m_dwCreationWidth/Height
    std::string out_dir;
};
Settings &settings();

// The framework's window: its client rectangle is the back buffer's size.
HWND window_handle();
void set_window_size(unsigned width, unsigned height);
bool is_window(HWND hwnd, unsigned *width, unsigned *height);

// A fatal framework error was reported (message already on stderr).
void set_fatal();
bool fatal();

bool quit_requested();
void clear_quit();

void set_missing_media(const std::string &name);
const std::string &missing_media();

} // namespace d3dx_compat_framework
