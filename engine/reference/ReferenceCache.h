#pragma once
// The on-disk cache of reference AO images. computeReferenceAO uses it when
// ReferenceOptions::cacheDir is set; call these directly only to inspect or prune.
//
// One file a result: <cacheDir>/ao-<32 hex digits>.rtgiref, named after a hash of every
// input that decides the values (scene geometry, G-buffer arrays, radius, ray counts,
// target error, origin offset, seed, and a version of the algorithm), never of options
// that only change speed (threads) or reporting (progress).
//
// Layout (native byte order; a cache is a local build artefact): "RTGIREF1", u32 format
// version, u32 width, u32 height, u32 reserved, 16-byte key, u64 total rays, f64 seconds,
// u64 invalid pixels, f32 ao[n], f32 stdError[n], u16 rays[n], 16-byte hash of all the
// bytes before it.
//
// Files are written to a temporary name in the same directory and renamed, so a reader
// sees a whole file or none. A file that fails any check (size, magic, version, key,
// checksum, a value out of range) is ignored with a warning and recomputed, never trusted.
//
//     auto key = referenceCacheKey(scene, gbuffer, options);
//     ReferenceResult r;
//     if (loadReferenceCache(referenceCachePath(dir, key), key, w, h, r)) ...
#include <filesystem>
#include <span>
#include <string>

#include "reference/ReferenceAO.h"

namespace rtgi::reference {

Hash128 referenceCacheKey(const ReferenceScene& scene, const GBufferSamples& gbuffer,
                          const ReferenceOptions& options);

std::filesystem::path referenceCachePath(const std::filesystem::path& cacheDir, const Hash128& key);

// True when `file` held a valid result for `key` at width x height (then `out` is filled,
// with fromCache = true). A missing file returns false quietly; an unusable one returns
// false with a warning logged.
bool loadReferenceCache(const std::filesystem::path& file, const Hash128& key, int width,
                        int height, ReferenceResult& out);

// The same checks on a cache file's bytes already in memory (loadReferenceCache reads the
// file and calls this); `name` names them in the warning. Every size is checked against
// bytes.size() before anything is allocated.
bool parseReferenceCache(std::span<const unsigned char> bytes, const std::string& name, const Hash128& key,
                         int width, int height, ReferenceResult& out);

// Writes atomically (temp file + rename), creating the directory. Throws rtgi::Error.
void storeReferenceCache(const std::filesystem::path& file, const ReferenceResult& result);

} // namespace rtgi::reference
