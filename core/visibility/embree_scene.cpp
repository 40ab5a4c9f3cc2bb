#include "visibility/embree_scene.h"

#include <pmmintrin.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <string>

#include "common/error.h"

namespace vp {

namespace {

// Embree reports through a C callback, which must not throw: keep the message for check() to raise.
thread_local std::string last_embree_message;

void on_embree_error(void*, RTCError, const char* message) {
  last_embree_message = message ? message : "";
}

void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) {
    throw Error(ErrorCode::internal, std::string("Embree failed to ") + what + ": " +
                                         last_embree_message + " (error " +
                                         std::to_string(static_cast<int>(code)) + ")");
  }
}

// Embree's commit sets flush-to-zero on the calling thread and builds on TBB. A thread's TBB arena
// keeps the floating-point mode of the moment it is made, for every task it ever runs; were it
// made inside the commit, all the thread's later work (registrations, queries) would flush
// subnormals. Made here first, in the caller's own mode.
void enter_task_arena() {
  tbb::parallel_for(0, 1, [](int) {});
}

}  // namespace

EmbreeScene::EmbreeScene(const Mesh& mesh) {
  enter_task_arena();
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error(ErrorCode::internal, "Embree device could not be created");
  rtcSetDeviceErrorFunction(device_, on_embree_error, nullptr);
  try {
    scene_ = rtcNewScene(device_);
    check(device_, "create a scene");
    // Robust traversal: rays through shared edges must not slip through (we count hits per
    // triangle).
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.vertices.size()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    check(device_, "allocate geometry buffers");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      vertices[3 * i + 0] = static_cast<float>(mesh.vertices[i].x);
      vertices[3 * i + 1] = static_cast<float>(mesh.vertices[i].y);
      vertices[3 * i + 2] = static_cast<float>(mesh.vertices[i].z);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it now
    rtcCommitScene(scene_);
    check(device_, "build the scene");
  } catch (...) {
    if (scene_) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

FlushDenormals::FlushDenormals() : saved_(_mm_getcsr()) {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

FlushDenormals::~FlushDenormals() {
  _mm_setcsr(saved_);
}

}  // namespace vp
