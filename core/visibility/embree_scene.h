#pragma once
// RAII for an Embree device and a robust static triangle scene of a mesh. Errors from Embree become
// vp::Error(internal) through one error callback registered on the device.
#include <embree3/rtcore.h>

#include "mesh/mesh.h"

namespace vp {

class EmbreeScene {
 public:
  explicit EmbreeScene(const Mesh& mesh);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene scene() const { return scene_; }
  RTCDevice device() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

/// Flush-to-zero and denormals-are-zero on the calling thread while it lives (Embree's advice for
/// speed), the thread's previous mode restored after: the visibility loop runs on TBB's shared
/// workers, which go on to run queries and registrations that must see IEEE arithmetic.
class FlushDenormals {
 public:
  FlushDenormals();
  ~FlushDenormals();
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned int saved_;
};

}  // namespace vp
