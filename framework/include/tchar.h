/* tchar.h - the Win32 subset of the headless DX8.1 framework (dx8_win32.h). */
#include "dx8_win32.h"
