// room_files_main.cpp - `room_files DIR`: writes the default room as
// DIR/room.obj, room.mtl, room.x and room_floor.bmp (room_files.h), each
// atomically. Exit 0, 1 (a file could not be written: the message names it),
// 2 (bad arguments: usage).
#include "room_files.h"

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char **argv)
{
    if (argc != 2 || !std::strcmp(argv[1], "--help") || argv[1][0] == '\0' || argv[1][0] == '-') {
        std::fprintf(argc == 2 && !std::strcmp(argv[1], "--help") ? stdout : stderr,
                     "usage: room_files DIR\n"
                     "  writes vcp_mirror's default room into DIR: room.obj + room.mtl, room.x, room_floor.bmp\n");
        return argc == 2 && !std::strcmp(argv[1], "--help") ? 0 : 2;
    }
    std::string error;
    if (!vcp::write_room_files(argv[1], &error)) {
        std::fprintf(stderr, "room_files: %s\n", error.c_str());
        return 1;
    }
    return 0;
}
