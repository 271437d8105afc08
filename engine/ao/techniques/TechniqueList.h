#pragma once
// The AO techniques, one row each: the only place a method's name is written.
//
//     X(enumerator, name, label, module, variant, help)
//
// enumerator: its AOMethod; name: what --method, scene files ("ao": {"method": ...}) and
// rtgi-tradeoff call it; label: how tables and the overlay title it; module: the
// technique module that draws it (rows may share one, told apart by variant); help: one
// line for --help. Row order is the F3 order (after "none") and the order of every list.
//
// Adding a technique: write its module (techniques/<Name>Technique.{h,cpp} defining
// kModule_<module>), its shaders and tests, then add its row here.
#define RTGI_AO_TECHNIQUES(X)                                                                          \
    X(SSAO, "ssao", "SSAO", ssao, 0, "screen-space AO: samples in a sphere (thesis 3.1.4)")             \
    X(HAAONear, "haao-near", "HAAO near", haao, 0, "HAAO near occluders, image-space pixels (3.1.5)")   \
    X(HAAOFar, "haao-far", "HAAO far", haao, 1, "HAAO distant occluders from a coarse buffer (3.1.5)") \
    X(HAAOCombined, "haao", "HAAO combined", haao, 2, "HAAO near and far, added (3.1.5)")             \
    X(GTAO, "gtao", "GTAO", horizon, 0, "ground-truth AO: horizons in screen-space slices (Jimenez 2016)") \
    X(Bitmask, "bitmask", "Visibility bitmask", horizon, 1, "slices of 32 sectors, occluders of a thickness (Therrien 2023)") \
    X(SSRT, "ssrt", "SSRT", ssrt, 0, "screen-space rays: cosine-weighted rays marched through the depth buffer") \
    X(RTAO, "rtao", "RTAO", rtao, 0, "scene rays: the reference's rays traced through the scene's BVH on the GPU") \
    X(Hybrid, "hybrid", "Hybrid", hybrid, 0, "rtao's rays marched on screen first, traced in the BVH where the screen cannot answer")
