// room_files.h - the default room (default_scene()) as files: a Wavefront OBJ
// + MTL, a DirectX .x text file and the floor texture as a 24-bit BMP, the
// same geometry and materials in each (the article's room was a .x model).
// The checked-in copies in sample/vcp_mirror/data/ are room_files' output; a
// test regenerates them and compares byte for byte.
//
// The .x: a Frame "room" (FrameTransformMatrix: scale 2) holding one Frame per
// object, named as the OBJ's objects (FrameTransformMatrix: a rotation by a
// multiple of 90 degrees about y), each with one Mesh (MeshNormals,
// MeshTextureCoords, MeshMaterialList with one Material: faceColor = MTL Kd,
// emissiveColor = Ke, TextureFilename = map_Kd) in the frame's own
// coordinates; "mirror" is a Frame with a one-polygon Mesh. The transforms'
// entries are 0, +-1 and powers of two, so D3DXLoadMeshFromX's matrix chain
// reproduces the OBJ's float positions exactly; normals and OBJ texture
// coordinates are picked (within an ulp of the room's) so that both loaders
// end with the same floats (see room_files.cpp).
// DOES NOT: carry the lights or camera (neither format has the room's; the
// loaders place a camera and light of their own).
#ifndef VCP_MIRROR_ROOM_FILES_H
#define VCP_MIRROR_ROOM_FILES_H

#include <string>

namespace vcp {

struct RoomFiles {
    std::string obj, mtl, x, floor_bmp; // contents
};

// The names they are written under (room.obj's mtllib and map_Kd, room.x's TextureFilename).
constexpr const char *kRoomObj = "room.obj", *kRoomMtl = "room.mtl", *kRoomX = "room.x",
                     *kRoomFloorBmp = "room_floor.bmp";

RoomFiles make_room_files();

// Writes the four files into `dir` (each atomically). false + *error.
bool write_room_files(const std::string &dir, std::string *error);

} // namespace vcp

#endif
