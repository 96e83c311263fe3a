// room.x through an independent reader (assimp's .x importer): the file is a
// standard text .x, not one only our parser takes. Its frame tree is the OBJ's
// objects in order, one mesh each, with the OBJ's triangle counts, and each
// object's bounding box through assimp's node transforms is the OBJ's (1e-5 m).
// Mutation caught (checked): a matrix written as "2,0,0,..." (assimp 5.2 reads
// a decimal comma there and fails the file).
#include "scene.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <string>

namespace {

const std::string kDir = VCP_ROOM_DATA_DIR;

TEST(RoomFilesAssimp, RoomXIsAStandardXFile)
{
    Assimp::Importer importer;
    const aiScene *x = importer.ReadFile(kDir + "/room.x", aiProcess_MakeLeftHanded); // assimp mirrors .x into right-handed z; this undoes it
    ASSERT_NE(x, nullptr) << importer.GetErrorString();
    const vcp::SceneLoad obj = vcp::load_obj_scene(kDir + "/room.obj");
    ASSERT_TRUE(obj.ok) << obj.error;
    const aiNode *room = x->mRootNode;
    if (std::string(room->mName.C_Str()) != "room" && room->mNumChildren == 1) room = room->mChildren[0];
    ASSERT_STREQ(room->mName.C_Str(), "room");
    ASSERT_EQ(room->mNumChildren, obj.scene.meshes.size() + 1); // + the mirror
    for (unsigned i = 0; i < room->mNumChildren; ++i) {
        const aiNode *n = room->mChildren[i];
        ASSERT_EQ(n->mNumMeshes, 1u) << n->mName.C_Str();
        const aiMesh *m = x->mMeshes[n->mMeshes[0]];
        const aiMatrix4x4 to_world = room->mTransformation * n->mTransformation;
        aiVector3D lo(FLT_MAX, FLT_MAX, FLT_MAX), hi(-FLT_MAX, -FLT_MAX, -FLT_MAX);
        for (unsigned v = 0; v < m->mNumVertices; ++v) {
            const aiVector3D p = to_world * m->mVertices[v];
            lo = aiVector3D(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
            hi = aiVector3D(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
        }
        D3DXVECTOR3 olo(FLT_MAX, FLT_MAX, FLT_MAX), ohi(-FLT_MAX, -FLT_MAX, -FLT_MAX);
        if (i == obj.scene.meshes.size()) {
            EXPECT_STREQ(n->mName.C_Str(), "mirror");
            EXPECT_EQ(m->mNumFaces, 1u);
            for (const D3DXVECTOR3 &p : obj.scene.mirror) D3DXVec3Minimize(&olo, &olo, &p), D3DXVec3Maximize(&ohi, &ohi, &p);
        } else {
            const vcp::Mesh &om = obj.scene.meshes[i];
            EXPECT_EQ(std::string(n->mName.C_Str()) + "/" + n->mName.C_Str(), om.name);
            EXPECT_EQ(m->mNumFaces, om.indices.size() / 3) << om.name;
            for (const vcp::Vertex &v : om.vertices) D3DXVec3Minimize(&olo, &olo, &v.position), D3DXVec3Maximize(&ohi, &ohi, &v.position);
        }
        EXPECT_NEAR(lo.x, olo.x, 1e-5f) << n->mName.C_Str();
        EXPECT_NEAR(lo.y, olo.y, 1e-5f) << n->mName.C_Str();
        EXPECT_NEAR(lo.z, olo.z, 1e-5f) << n->mName.C_Str();
        EXPECT_NEAR(hi.x, ohi.x, 1e-5f) << n->mName.C_Str();
        EXPECT_NEAR(hi.y, ohi.y, 1e-5f) << n->mName.C_Str();
        EXPECT_NEAR(hi.z, ohi.z, 1e-5f) << n->mName.C_Str();
    }
}

} // namespace
