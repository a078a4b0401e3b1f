#include "gpu_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "command_recorder.h"
#include "compute_pipelines.h"
#include "device_buffers.h"
#include "gpu_context.h"
#include "scene_geometry.h"
#include "stages/stages.h"
#include "transforms.h"

namespace ro {

using namespace gpu;

GpuRenderer::GpuRenderer(const GpuOptions& options)
    : context_(std::make_unique<GpuContext>(options.device, options.validation.value_or(validation_requested()))),
      work_items_cap_(options.max_work_items),
      pipelines_(std::make_unique<ComputePipelines>(*context_)),
      buffers_(std::make_unique<DeviceBuffers>(*context_)),
      recorder_(std::make_unique<CommandRecorder>(*context_, TIMESTAMPS)),
      work_capacity_(std::uint32_t(std::min<std::uint64_t>(std::max<std::uint32_t>(options.initial_work_items, 1), max_work_items()))),
      clip_capacity_(std::uint32_t(std::min<std::uint64_t>(std::max<std::uint32_t>(options.initial_clip_parts, 1), max_clip_parts()))) {
#ifdef RASTER_LEAK_SWITCH
  // Sanitizer builds only: RASTER_TEST_LEAK=1 leaks one allocation here, so the asan run can show
  // that LeakSanitizer still reports the project's own leaks with the driver kept loaded
  // (tests/gpu/CMakeLists.txt, gpu.asan.deliberate_leak_is_caught).
  if (const char* leak = std::getenv("RASTER_TEST_LEAK"); leak && std::strcmp(leak, "1") == 0) {
    static char* volatile dropped;  // volatile: the allocation and the drop are not optimised away
    dropped = new char[64];
    dropped[0] = 1;
    dropped = nullptr;
  }
#endif
}

GpuRenderer::~GpuRenderer() {
  if (context_) vkDeviceWaitIdle(context_->device());
  recorder_.reset();
  buffers_.reset();
  pipelines_.reset();
}

std::uint64_t GpuRenderer::max_work_items() const {
  const std::uint64_t range = context_->properties().limits.maxStorageBufferRange / 8;  // 8 bytes a work item
  return work_items_cap_ != 0 ? std::min(range, work_items_cap_) : range;
}

std::uint64_t GpuRenderer::max_clip_parts() const {
  return context_->properties().limits.maxStorageBufferRange / sizeof(GpuClipPart);
}

void GpuRenderer::set_numeric(int subpixel_bits, float guard_band_pixels, bool edge32, std::uint32_t float_edges) {
  // Snapped |X| <= 2^29 and samples below 2^(14 + bits) keep every edge product below 2^62 and
  // a clipped polygon's twice-area below 2^61 (numerics.md, the range proof).
  if (subpixel_bits < 1 || subpixel_bits > 16 || !(guard_band_pixels > 0.0f) ||
      double(guard_band_pixels) * std::ldexp(1.0, subpixel_bits) > std::ldexp(1.0, 29))
    throw std::invalid_argument("fixed point of " + std::to_string(subpixel_bits) + " bits with a guard band of " +
                                std::to_string(guard_band_pixels) + " pixels can overflow int64");
  subpixel_bits_ = subpixel_bits;
  guard_band_ = guard_band_pixels;
  edge32_ = edge32;
  if (float_edges == 3 && !context_->has_float64())
    throw DeviceError("the float64 variant needs shaderFloat64, which " + device_name() + " does not have");
  float_edges_ = float_edges > 4 ? 0 : float_edges;
}

bool GpuRenderer::has_float64() const { return context_->has_float64(); }
bool GpuRenderer::writes_colour_in_place() const { return context_->imports_host_memory(); }

std::string GpuRenderer::device_name() const { return context_->properties().deviceName; }

RenderResult GpuRenderer::render(const LoadedScene& loaded, Mode mode, float angle_deg, const FrameRequest& request) {
  RenderResult r;
  render(loaded, mode, angle_deg, r, request);
  return r;
}

// The meshes and textures, uploaded when they change (kept only once every upload succeeded).
void GpuRenderer::upload_geometry(const LoadedScene& loaded) {
  if (geometry_ && geometry_->holds(loaded)) return;
  geometry_.reset();
  auto fresh = std::make_unique<SceneGeometry>(flatten_geometry(loaded));
  DeviceBuffers& b = *buffers_;
  b.upload(BINDING_POSITIONS, fresh->positions, "positions");
  b.upload(BINDING_NORMALS, fresh->normals, "normals");
  b.upload(BINDING_UVS, fresh->uvs, "uvs");
  b.upload(BINDING_INDICES, fresh->indices, "indices");
  b.upload(BINDING_TEXELS, fresh->texels, "texels");
  geometry_ = std::move(fresh);
}

void GpuRenderer::render(const LoadedScene& loaded, Mode mode, float angle_deg, RenderResult& r, const FrameRequest& request) {
  const Scene& scene = loaded.scene;
  // The plan and the gpu's own choices apply to planned frames of the int64 fixed-point grids
  // (the contract's and the study's fixed variants); the 32-bit wrapping and float variants run whole.
  const bool leaving_out = !request.full && !edge32_ && float_edges_ == 0;
  const FramePlan plan = plan_frame(loaded, mode, angle_deg, request.outputs, !leaving_out, FixedGrid{subpixel_bits_, guard_band_});
  begin_frame(mode, r);
  Framebuffer& fb = r.framebuffer;
  if (fb.width != scene.width || fb.height != scene.height || fb.has_depth() != plan.write_depth ||
      fb.has_ids() != plan.write_ids || fb.has_texels() != plan.write_texels)
    fb.resize(scene.width, scene.height, plan.write_depth, plan.write_ids, plan.write_texels);  // overwritten below
  r.stats.backend = "gpu";
  r.stats.left_out = plan.left_out;
  const auto start = std::chrono::steady_clock::now();
  upload_geometry(loaded);

  GpuFrameChoices& choices = choices_;
  GpuFrame f{*context_, *buffers_, *pipelines_, *recorder_, plan, choices, mode, Numeric{}};
  f.objects = frame_objects(loaded, *geometry_, angle_deg, r);
  choices = choose_frame(plan, mode, leaving_out, std::uint32_t(scene.width), f.objects);
  const FrameTransforms frame = frame_transforms(scene);
  // Clipping from the start where the last frame clipped, and always in perspective (every
  // triangle goes through the clip); setup counts the triangles that need it either way.
  f.numeric = Numeric{clipping_ || frame.perspective, subpixel_bits_, edge32_, float_edges_};
  GpuParams& params = f.params;
  params.width = std::uint32_t(scene.width);
  params.height = std::uint32_t(scene.height);
  params.mode = std::uint32_t(mode);
  params.object_count = std::uint32_t(f.objects.size());
  params.vertex_count = geometry_->vertex_count();
  params.triangle_count = geometry_->triangle_count();
  params.tiles_x = (params.width + TILE_SIZE - 1) / TILE_SIZE;
  params.background = pack_rgb(scene.background);
  params.guard_band = guard_band_;
  params.small_edge_extent = gpu::small_edge_extent(subpixel_bits_);
  params.near_w = frame.perspective ? frame.near : 0.0f;
  f.pixels = std::uint64_t(params.width) * params.height;
  f.tile_count = std::uint64_t(params.tiles_x) * ((params.height + TILE_SIZE - 1) / TILE_SIZE);
  buffers_->upload(BINDING_OBJECTS, f.objects, "objects");
  size_vertex_stage(f);
  size_raster(f);
  size_wireframe(f);
  size_resolve(f);
  f.host_colour = fb.colour.data();
  const ColourImport colour_import(f, fb);  // the caller's colour buffer, where the device can write it in place

  run_geometry(f, request.full);
  count_setup(f, r.stats);
  clipping_ = f.counters()[COUNTER_CLIPPED] > 0;
  choose_after_setup(choices, f.counters(), f.numeric.clipping, work_capacity_,
                     context_->properties().limits.maxComputeWorkGroupCount[0]);
  run_fragments(f);
  read_back(f, fb);

  for (LeftOut& l : gpu_left_out(choices, subpixel_bits_, params.small_edge_extent)) r.stats.left_out.push_back(std::move(l));
  r.stats.stage_ms = stage_times(f);
  r.stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  context_->throw_on_validation_messages();
}

void GpuRenderer::run_geometry(GpuFrame& f, bool full) {
  pipelines_->set_plan(setup_plan_bits(f.plan, f.choices));
  CommandRecorder& r = *recorder_;
  regrows_ = 0;
  for (;; ++regrows_) {
    size_triangle_setup(f, clip_capacity_);
    size_binning(f, work_capacity_);
    buffers_->write_descriptors(pipelines_->descriptors());
    r.begin();
    clear_counters(f);
    clear_wireframe(f);
    clear_depth_keys(f, full);
    clear_tiles(f);
    prefill_unresolved(f);
    f.barrier();
    r.timestamp(0);
    record_vertex_stage(f);
    f.barrier();
    r.timestamp(1);
    record_triangle_setup(f);
    f.barrier();
    r.timestamp(2);
    record_binning(f);
    f.host_barrier();
    r.timestamp(3);
    r.submit();
    std::fill_n(f.host_colour, f.host_filled, f.params.background);  // while the device fills the rest
    r.wait();
    if (!setup_needs_rerun(f, clip_capacity_, max_clip_parts()) && !binning_needs_rerun(f, work_capacity_, max_work_items()))
      return;
  }
}

void GpuRenderer::run_fragments(GpuFrame& f) {
  pipelines_->set_plan(keyed_plan_bits(f.plan, f.choices));
  CommandRecorder& r = *recorder_;
  DeviceBuffers& b = *buffers_;
  const std::uint64_t keys_cleared = std::max(b.depth_keys_cleared, f.pixels);  // filled, or cleared before
  if (!f.choices.wireframe) b.depth_keys_cleared = 0;  // until the resolve has put them back
  r.begin();
  r.timestamp(4);
  if (f.choices.wireframe) record_wireframe(f);
  else record_raster(f, work_capacity_);
  f.barrier();
  r.timestamp(5);
  record_resolve(f);
  f.host_barrier();
  r.timestamp(6);
  r.submit_and_wait();
  if (!f.choices.wireframe) b.depth_keys_cleared = keys_cleared;
}

RenderResult render_gpu(const LoadedScene& scene, Mode mode, float angle_deg, const GpuOptions& options) {
  GpuRenderer renderer(options);
  return renderer.render(scene, mode, angle_deg);
}

}  // namespace ro
