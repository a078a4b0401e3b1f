#include "vk_raster_pipeline.h"

#include <cstddef>
#include <cstring>
#include <vector>

#include "descriptor_layout.h"
#include "shader_module.h"
#include "vk_check.h"

namespace ro::gpu {

static_assert(sizeof(VkRasterPush) == 32 && offsetof(VkRasterPush, wire_colour) == 20);
static_assert(sizeof(VkRasterVertex) == 36 && offsetof(VkRasterVertex, r) == 16 && offsetof(VkRasterVertex, u) == 28);
static_assert(sizeof(VkRasterLineVertex) == 16 && offsetof(VkRasterLineVertex, triangle) == 8);

namespace {

// A pipeline's rasterization, depth, blend and dynamic states (pointers between them: not copied).
struct FixedFunction {
  VkPipelineRasterizationLineStateCreateInfoEXT line_state{};
  VkPipelineRasterizationStateCreateInfo raster{};
  VkPipelineMultisampleStateCreateInfo multisample{};
  VkPipelineDepthStencilStateCreateInfo depth{};
  std::array<VkPipelineColorBlendAttachmentState, 3> blend{};
  VkPipelineColorBlendStateCreateInfo blend_state{};
  VkDynamicState dynamic_states[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{};

  FixedFunction(VkRasterPass pass, bool bresenham, bool no_flip) {
    line_state.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT;
    line_state.lineRasterizationMode = VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT;
    raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
    raster.pNext = bresenham ? &line_state : nullptr;
    raster.depthClampEnable = VK_FALSE;  // z clipped to [0,1], the contract's near/far planes
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = pass == VkRasterPass::triangles ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;  // the host picks the outlines
    // Contract: front-facing = counter-clockwise in the y-up window. After the y flip the same
    // triangle is counter-clockwise as Vulkan measures it (its area formula has the minus sign of
    // a y-down frame), so COUNTER_CLOCKWISE is front and BACK culls what the contract culls.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    if (no_flip) raster.frontFace = VK_FRONT_FACE_CLOCKWISE;  // test only: without the flip the winding reverses
    raster.lineWidth = 1.0f;
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
    depth.depthTestEnable = pass == VkRasterPass::wire_colour ? VK_FALSE : VK_TRUE;
    depth.depthWriteEnable = depth.depthTestEnable;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;  // strictly less: the earlier triangle wins a tie
    // Triangles write all three; the wireframe's colour pass only colour, its id pass only the id.
    for (int i = 0; i < 3; ++i) {
      const bool on = pass == VkRasterPass::triangles || (pass == VkRasterPass::wire_colour ? i == ATT_COLOUR : i == ATT_ID);
      blend[i].colorWriteMask = on ? VK_COLOR_COMPONENT_R_BIT : 0;
    }
    blend_state.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend_state.attachmentCount = 3;
    blend_state.pAttachments = blend.data();
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
  }
  FixedFunction(const FixedFunction&) = delete;
  FixedFunction& operator=(const FixedFunction&) = delete;
};

}  // namespace

// The render pass last: if it throws, the descriptor layout (a member) is all there is to free.
VkRasterPipelines::VkRasterPipelines(const VkRasterDevice& d, bool no_flip)
    : d_(d),
      no_flip_(no_flip),
      // The fragment shaders' two storage buffers (VKR_BINDING_TEXELS, VKR_BINDING_FACETED).
      descriptors_(std::make_unique<DescriptorLayout>(d.device(), std::vector<VkDescriptorType>(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                                                      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                                      std::uint32_t(sizeof(VkRasterPush)))) {
  render_pass = create_render_pass(d.device());
}

VkRasterPipelines::~VkRasterPipelines() {
  destroy_attachments();
  for (auto& [key, p] : pipelines_) vkDestroyPipeline(d_.device(), p, nullptr);
  for (auto& [name, m] : modules_) vkDestroyShaderModule(d_.device(), m, nullptr);
  vkDestroyRenderPass(d_.device(), render_pass, nullptr);
}

VkShaderModule VkRasterPipelines::module(const char* name) {
  VkShaderModule& m = modules_[name];
  if (!m) m = create_shader_module(d_.device(), name);
  return m;
}

VkPipeline VkRasterPipelines::pipeline(VkRasterPass pass, std::uint32_t mode, bool perspective) {
  const bool wire = pass != VkRasterPass::triangles;
  perspective = perspective && !wire;  // lines are the host's snapped ends either way
  VkPipeline& p = pipelines_[{int(pass), (wire ? 0u : mode) | (perspective ? 0x100u : 0u)}];
  if (p) return p;
  const VkSpecializationMapEntry entry{0, 0, 4};
  const VkSpecializationInfo spec{1, &entry, 4, &mode};
  const VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT,
       module(wire ? "vk_raster_wire.vert" : perspective ? "vk_raster_persp.vert" : "vk_raster.vert"), "main", nullptr},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT,
       module(wire ? "vk_raster_wire.frag" : perspective ? "vk_raster_persp.frag" : "vk_raster.frag"), "main",
       wire ? nullptr : &spec}};

  const VkVertexInputBindingDescription binding{0, wire ? std::uint32_t(sizeof(VkRasterLineVertex)) : std::uint32_t(sizeof(VkRasterVertex)),
                                                VK_VERTEX_INPUT_RATE_VERTEX};
  const VkVertexInputAttributeDescription tri_attrs[3] = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(VkRasterVertex, x)},
                                                          {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(VkRasterVertex, r)},
                                                          {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(VkRasterVertex, u)}};
  const VkVertexInputAttributeDescription line_attrs[2] = {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(VkRasterLineVertex, x)},
                                                           {1, 0, VK_FORMAT_R32_UINT, offsetof(VkRasterLineVertex, triangle)}};
  VkPipelineVertexInputStateCreateInfo input{};
  input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  input.vertexBindingDescriptionCount = 1;
  input.pVertexBindingDescriptions = &binding;
  input.vertexAttributeDescriptionCount = wire ? 2 : 3;
  input.pVertexAttributeDescriptions = wire ? line_attrs : tri_attrs;
  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = wire ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{};
  viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  FixedFunction ff(pass, wire && d_.bresenham_lines(), no_flip_);
  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &ff.raster;
  info.pMultisampleState = &ff.multisample;
  info.pDepthStencilState = &ff.depth;
  info.pColorBlendState = &ff.blend_state;
  info.pDynamicState = &ff.dynamic;
  info.layout = descriptors_->layout();
  info.renderPass = render_pass;
  VK_CHECK(vkCreateGraphicsPipelines(d_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &p));
  return p;
}

void VkRasterPipelines::bind_storage(const MappedBuffer& texels, const MappedBuffer& faceted) {
  descriptors_->write({{texels.buffer, 0, VK_WHOLE_SIZE}, {faceted.buffer, 0, VK_WHOLE_SIZE}}, {});
}

}  // namespace ro::gpu
