#pragma once

namespace studyrun {
/// Semantic version of the engine, recorded with every run.
const char* EngineVersion();
/// Short git revision of the source tree the binary was built from ("unknown" outside git).
const char* GitRevision();
/// Version of the physical models. Part of every case's content hash: bump it when a
/// change to the physics or numerics changes results, so resumed studies recompute.
inline constexpr const char* kModelVersion = "model-1";
}  // namespace studyrun
