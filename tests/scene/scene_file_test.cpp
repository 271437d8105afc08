// SceneFile: the shipped scenes parse; each kind of bad file gives an error that names the
// file, the JSON path and what is wrong. The "ao" section is read as an application reads
// it, by the AO library (ao::readAOSection).
#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "core/Error.h"
#include "ao/AOOverrides.h"
#include "scene/SceneFile.h"

namespace rtgi::test {
namespace {

namespace fs = std::filesystem;

// A folder with a scene file's neighbours: an (empty) model the parser only checks exists.
fs::path fixture() {
    const fs::path dir = outputDir("SceneFileTest");
    std::ofstream(dir / "box.obj") << "v 0 0 0\n";
    fs::create_directories(dir / "data/models");
    std::ofstream(dir / "data/models/far.obj") << "v 0 0 0\n";
    return dir;
}

SceneDescription parse(const std::string& text, const SceneFileOptions& options = {}) {
    return parseSceneText(text, fixture() / "test.json", options);
}

// The message parseSceneText (or reading its "ao" section) throws for `text`, or "" when
// it parses.
std::string errorOf(const std::string& text) {
    try {
        const SceneDescription d = parse(text);
        ao::readAOSection(d.ao, d.file);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

TEST(SceneFileTest, ReadsEveryField) {
    const SceneDescription d = parse(R"({
      "models": [{"path": "box.obj", "name": "crate", "translate": [1, 2, 3], "rotate": [0, 90, 0], "scale": 2,
                  "animation": {"name": "run", "speed": 0.5}},
                 {"path": "box.obj", "rotate": {"quaternion": [2, 0, 0, 0]}, "scale": [1, 2, 3], "selectable": false}],
      "lights": [{"type": "point", "colour": [1, 0.5, 0.25], "intensity": 2, "position": [0, 5, 0], "range": 9,
                  "motion": {"circle": {"centre": [1, 1, 1], "radius": 3, "speed": 0.5}}}],
      "camera": {"eye": [0, 1, 5], "target": [0, 1, 0], "fov": 45, "near": 0.5, "far": 50,
                 "path": [{"time": 0, "eye": [0, 0, 0], "target": [0, 0, -1]},
                          {"time": 2, "eye": [2, 0, 0], "target": [2, 0, -1]}]},
      "ao": {"method": "haao-near", "samples": 64, "radius": 0.5, "falloff": 2, "epsilon": 0.1, "strength": 1.5,
             "blur": false, "denoise": true, "temporal": false, "precision": "fp32", "resolution": "half", "neighbourhood": "random", "aoOnAllLight": true,
             "view": "normals"},
      "ambient": 0.3
    })");
    ASSERT_EQ(d.models.size(), 2u);
    EXPECT_EQ(d.models[0].name, "crate");
    EXPECT_EQ(d.models[1].name, "box.obj");
    EXPECT_EQ(d.models[0].path.filename(), "box.obj");
    EXPECT_EQ(d.models[0].transform.translate, glm::vec3(1, 2, 3));
    EXPECT_EQ(d.models[0].transform.scale, glm::vec3(2));
    EXPECT_NEAR(glm::angle(d.models[0].transform.rotate), glm::radians(90.0f), 1e-5);
    EXPECT_NEAR(glm::length(d.models[1].transform.rotate), 1.0f, 1e-6) << "quaternions are normalised";
    EXPECT_EQ(d.models[1].transform.scale, glm::vec3(1, 2, 3));
    EXPECT_FALSE(d.models[1].selectable);
    ASSERT_TRUE(d.models[0].animation);
    EXPECT_EQ(d.models[0].animation->name, "run");
    EXPECT_FLOAT_EQ(d.models[0].animation->speed, 0.5f);
    ASSERT_EQ(d.lights.size(), 1u);
    EXPECT_EQ(d.lights[0].colour, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(d.lights[0].range, 9);
    ASSERT_TRUE(d.lights[0].circle);
    EXPECT_FLOAT_EQ(d.lights[0].circle->radius, 3);
    EXPECT_EQ(*d.camera.eye, glm::vec3(0, 1, 5));
    EXPECT_FLOAT_EQ(d.camera.fovDegrees, 45);
    EXPECT_FLOAT_EQ(*d.camera.nearPlane, 0.5f);
    const CameraKeyframe mid = d.camera.poseAt(1.0);
    EXPECT_NEAR(mid.eye.x, 1.0f, 1e-6) << "linear between keyframes";
    EXPECT_EQ(d.camera.poseAt(-5).eye, glm::vec3(0)) << "clamped before the first key";
    EXPECT_EQ(d.camera.poseAt(99).eye, glm::vec3(2, 0, 0)) << "clamped after the last key";
    ao::AOSettings s;
    ao::readAOSection(d.ao, d.file).applyTo(s);
    EXPECT_EQ(s.method, ao::AOMethod::HAAONear);
    EXPECT_EQ(s.samples, 64);
    EXPECT_FLOAT_EQ(s.radius, 0.5f);
    EXPECT_FLOAT_EQ(s.parameter("falloff"), 2);
    EXPECT_FLOAT_EQ(s.parameter("epsilon"), 0.1f);
    EXPECT_FLOAT_EQ(s.strength, 1.5f);
    EXPECT_FALSE(s.blur);
    EXPECT_EQ(s.denoise, std::optional<bool>(true));
    EXPECT_EQ(s.temporal, std::optional<bool>(false));
    EXPECT_TRUE(s.fp32);
    EXPECT_TRUE(s.halfResolution);
    EXPECT_EQ(s.parameter("neighbourhood"), 1.0f) << "random";
    EXPECT_TRUE(s.aoOnAllLight);
    EXPECT_EQ(s.view, ao::DebugView::Normals);
    EXPECT_FLOAT_EQ(*d.ambient, 0.3f);
}

TEST(SceneFileTest, UnsetAOFieldsKeepTheApplicationsValues) {
    const SceneDescription d = parse(R"({"builtin": "default", "ao": {"samples": 8}})");
    ao::AOSettings s;
    s.blur = true;
    s.radius = 7;
    ao::readAOSection(d.ao, d.file).applyTo(s);
    EXPECT_EQ(s.samples, 8);
    EXPECT_TRUE(s.blur);
    EXPECT_FLOAT_EQ(s.radius, 7);
    EXPECT_FALSE(s.denoise.has_value()) << "unset: the method's default decides";
    EXPECT_FALSE(s.temporal.has_value());
}

TEST(SceneFileTest, PathsResolveBesideTheFileThenAlongTheDataPath) {
    const fs::path dir = fixture();
    const SceneDescription d = parse(R"({"models": [{"path": "models/far.obj"}]})", {.dataPath = {dir / "data"}});
    EXPECT_EQ(d.models[0].path, (dir / "data/models/far.obj").lexically_normal());
}

TEST(SceneFileTest, ModelsInEveryReadFormatParseAndOthersAreNamed) {
    const fs::path dir = fixture();
    for (const char* name : {"m.ply", "m.OFF", "m.stl", "m.om", "m.3ds", "m.md2", "m.xyz"}) std::ofstream(dir / name) << "x";
    const SceneDescription d = parse(R"({"models": [{"path": "m.ply"}, {"path": "m.OFF"}, {"path": "m.stl"},
                                                    {"path": "m.om"}, {"path": "m.3ds"}, {"path": "m.md2"}]})");
    ASSERT_EQ(d.models.size(), 6u);
    EXPECT_EQ(d.models[1].path.filename(), "m.OFF");
    const std::string e = errorOf(R"({"models": [{"path": "box.obj"}, {"path": "m.xyz"}]})");
    EXPECT_NE(e.find("test.json: /models/1/path: 'm.xyz' is not a model format rtgi reads (3DS, OBJ, MD2, OFF, PLY, STL, OM"),
              std::string::npos)
        << e;
}

TEST(SceneFileTest, SyntaxErrorGivesLineAndColumn) {
    const std::string e = errorOf("{\n  \"models\": [\n    {\"path\": \"box.obj\",}\n  ]\n}");
    EXPECT_NE(e.find("test.json"), std::string::npos) << e;
    EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
    EXPECT_NE(e.find("line 3, column"), std::string::npos) << e;
}

TEST(SceneFileTest, MissingModelNamesThePathAndWhereItLooked) {
    const std::string e = errorOf(R"({"models": [{"path": "box.obj"}, {"path": "x.obj"}]})");
    EXPECT_NE(e.find("test.json: /models/1/path: file 'x.obj' not found (searched: "), std::string::npos) << e;
    EXPECT_NE(e.find(fixture().string()), std::string::npos) << e;
}

TEST(SceneFileTest, WrongTypeNamesTheExpectedType) {
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"samples": "many"}})").find("/ao/samples: expected a whole number, got string"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"models": {"path": "box.obj"}})").find("/models: expected an array of models, got object"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"models": [{"path": "box.obj", "translate": [1, 2]}]})")
                  .find("/models/0/translate: expected an array of 3 numbers"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"blur": 1}})").find("/ao/blur: expected true or false"), std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"temporal": "on"}})").find("/ao/temporal: expected true or false"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"denoise": 0}})").find("/ao/denoise: expected true or false"),
              std::string::npos);
    EXPECT_NE(errorOf("[1, 2]").find("test.json: /: expected an object, got array"), std::string::npos);
}

TEST(SceneFileTest, NegativeSampleCountIsOutOfRange) {
    const std::string e = errorOf(R"({"builtin": "default", "ao": {"samples": -4}})");
    EXPECT_NE(e.find("test.json: /ao/samples: must be 1 to 256, got -4"), std::string::npos) << e;
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"samples": 1000}})").find("must be 1 to 256"), std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"radius": 0}})").find("/ao/radius: must be positive"), std::string::npos);
}

TEST(SceneFileTest, UnknownMethodListsTheKnownOnes) {
    const std::string e = errorOf(R"({"builtin": "default", "ao": {"method": "hbao"}})");
    EXPECT_NE(e.find("/ao/method: unknown value 'hbao' (expected one of: none, ssao, haao-near, haao-far, haao, gtao, bitmask, ssrt, rtao, hybrid)"),
              std::string::npos)
        << e;
}

TEST(SceneFileTest, OtherMistakesAreNamed) {
    EXPECT_NE(errorOf(R"({"builtin": "default", "ao": {"samplse": 4}})").find("/ao/samplse: unknown key 'samplse'"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({})").find("needs 'models'"), std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "fancy"})").find("/builtin: unknown value 'fancy'"), std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "lights": [{"type": "spot"}]})").find("/lights/0/type: unknown value 'spot'"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"builtin": "default", "camera": {"path": [{"time": 1, "eye": [0,0,0], "target": [0,0,1]},
                                                                    {"time": 1, "eye": [0,0,0], "target": [0,0,1]}]}})")
                  .find("/camera/path/1/time: keyframe times must increase"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"models": [{"path": "box.obj", "rotate": {"quaternion": [0, 0, 0, 0]}}]})")
                  .find("/models/0/rotate/quaternion: a rotation quaternion must not be zero"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"models": [{"path": "box.obj", "scale": 0}]})").find("/models/0/scale: scale must not be zero"),
              std::string::npos);
}

// A number beyond float's range must not become an infinite position, nor one beyond
// double's escape as nlohmann's out_of_range instead of an rtgi::Error (fuzz/fuzz_scene.cpp
// reaches both).
TEST(SceneFileTest, NumbersBeyondRangeAreErrors) {
    const std::string big = errorOf(R"({"builtin": "default", "lights": [{"position": [0, 1e39, 0]}]})");
    EXPECT_NE(big.find("test.json: /lights/0/position/1: out of range for a float, got 1e+39"), std::string::npos) << big;
    EXPECT_NE(errorOf(R"({"models": [{"path": "box.obj", "scale": -1e300}]})").find("/models/0/scale: out of range for a float"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"models": [{"path": "box.obj", "rotate": {"quaternion": [1e39, 0, 0, 0]}}]})")
                  .find("/models/0/rotate/quaternion/0: out of range for a float"),
              std::string::npos);
    const std::string huge = errorOf(R"({"builtin": "default", "ambient": 1e400})");
    EXPECT_NE(huge.find("test.json: JSON error: number overflow parsing '1e400'"), std::string::npos) << huge;
    EXPECT_EQ(errorOf(R"({"builtin": "default", "lights": [{"position": [0, 3e38, 0]}]})"), "");
}

TEST(SceneFileTest, MissingFileSaysSo) {
    try {
        parseSceneFile("/nonexistent/scene.json");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.json: cannot open scene file"), std::string::npos) << e.what();
    }
}

// Every scene file shipped in scenes/ parses against the shared data. Absent data may stop
// a shipped scene only with a "not found" message naming the file; those scenes are listed
// and the test ends through RTGI_SKIP_MISSING (a failure under RTGI_STRICT=1).
TEST(SceneFileTest, ShippedScenesParse) {
    const fs::path dir = sourceDir() / "scenes";
    ASSERT_TRUE(fs::is_directory(dir));
    std::string absent;
    for (const char* name : {"default.json", "sponza.json", "sibenik.json", "cornell-box.json", "md2-crowd.json"}) {
        const fs::path file = dir / name;
        ASSERT_TRUE(fs::exists(file)) << file;
        try {
            const SceneDescription d = parseSceneFile(file, {.dataPath = {scenesDir()}});
            EXPECT_TRUE(!d.models.empty() || d.builtin == "default") << name;
            EXPECT_NO_THROW(ao::readAOSection(d.ao, d.file)) << name;
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("not found"), std::string::npos) << what;
            absent += std::string("\n  ") + name + ": " + what;
        }
    }
    if (!absent.empty()) RTGI_SKIP_MISSING() << "scene data absent (set RTGI_SCENES) for:" << absent;
}

} // namespace
} // namespace rtgi::test
