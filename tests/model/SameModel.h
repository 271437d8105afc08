#pragma once
// For the tests of the parallel loaders: a scoped $RTGI_THREADS, and a bit-exact model
// comparison (a parallel load must give the serial load's model, not a close one: "close"
// would hide a different summation order).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "model/C3DModel.h"

namespace rtgi::test {

// Sets $RTGI_THREADS (read by every parallelFor) for one scope.
class ScopedThreads {
public:
    explicit ScopedThreads(const char* n) {
        if (const char* e = std::getenv("RTGI_THREADS")) old_ = e;
        setenv("RTGI_THREADS", n, 1);
    }
    ~ScopedThreads() {
        if (old_) setenv("RTGI_THREADS", old_->c_str(), 1);
        else unsetenv("RTGI_THREADS");
    }
    ScopedThreads(const ScopedThreads&) = delete;
    ScopedThreads& operator=(const ScopedThreads&) = delete;

private:
    std::optional<std::string> old_;
};

template <class T>
bool sameBits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

// Vertices by their bytes (normals included), meshes in order with their indices,
// materials field by field (floats by their bits), textures, cameras and lights.
inline void expectSameModel(const C3DModel& a, const C3DModel& b) {
    EXPECT_EQ(a.summary(), b.summary());
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
        ASSERT_TRUE(sameBits(a.vertices[i], b.vertices[i])) << "vertex " << i;
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        EXPECT_EQ(a.meshes[m].name, b.meshes[m].name) << "mesh " << m;
        EXPECT_EQ(a.meshes[m].material, b.meshes[m].material) << "mesh " << m;
        ASSERT_EQ(a.meshes[m].indices, b.meshes[m].indices) << "mesh " << m;
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (std::size_t m = 0; m < a.materials.size(); ++m) {
        const Material &x = a.materials[m], &y = b.materials[m];
        EXPECT_EQ(x.name, y.name);
        EXPECT_TRUE(sameBits(x.ambient, y.ambient)) << x.name;
        EXPECT_TRUE(sameBits(x.diffuse, y.diffuse)) << x.name;
        EXPECT_TRUE(sameBits(x.specular, y.specular)) << x.name;
        EXPECT_TRUE(sameBits(x.shininess, y.shininess)) << x.name;
        EXPECT_TRUE(sameBits(x.opacity, y.opacity)) << x.name;
        EXPECT_EQ(x.twoSided, y.twoSided) << x.name;
        EXPECT_EQ(x.textures, y.textures) << x.name;
    }
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (std::size_t t = 0; t < a.textures.size(); ++t) {
        EXPECT_EQ(a.textures[t].name, b.textures[t].name);
        EXPECT_EQ(a.textures[t].path, b.textures[t].path);
    }
    EXPECT_EQ(a.cameras.size(), b.cameras.size());
    EXPECT_EQ(a.lights.size(), b.lights.size());
}

} // namespace rtgi::test
