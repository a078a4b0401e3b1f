#include "vk_raster_pipeline.h"

#include <cstddef>
#include <cstring>
#include <vector>

#include "instance.h"
#include "shader_module.h"
#include "vk_check.h"

namespace ro::gpu {

static_assert(sizeof(VkRasterPush) == 32 && offsetof(VkRasterPush, wire_colour) == 20);
static_assert(sizeof(VkRasterVertex) == 36 && offsetof(VkRasterVertex, r) == 16 && offsetof(VkRasterVertex, u) == 28);
static_assert(sizeof(VkRasterLineVertex) == 16 && offsetof(VkRasterLineVertex, triangle) == 8);

namespace {

bool format_has(VkPhysicalDevice d, VkFormat f, VkFormatFeatureFlags need) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(d, f, &p);
  return (p.optimalTilingFeatures & need) == need;
}

std::string unsuitable_reason(VkPhysicalDevice d) {
  VkPhysicalDeviceProperties p;
  vkGetPhysicalDeviceProperties(d, &p);
  if (p.apiVersion < VK_API_VERSION_1_2) return "needs Vulkan 1.2";
  VkPhysicalDeviceFeatures f;
  vkGetPhysicalDeviceFeatures(d, &f);
  if (!f.shaderInt64) return "no shaderInt64 (the shared equations' header declares int64)";
  if (!f.geometryShader) return "no geometryShader (gl_PrimitiveID in the fragment shader)";
  if (!f.independentBlend) return "no independentBlend (the wireframe's two passes write different attachments)";
  if (first_queue_family(d, VK_QUEUE_GRAPHICS_BIT) == UINT32_MAX) return "no graphics queue";
  if (!format_has(d, VKR_ID_FORMAT, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return "R32_UINT is not a colour attachment format";
  if (!format_has(d, VKR_DEPTH_FORMAT, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return "D32_SFLOAT is not a depth attachment format";
  return "";
}

std::uint32_t memory_type(const VkPhysicalDeviceMemoryProperties& m, std::uint32_t bits) {
  for (VkMemoryPropertyFlags want : {VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), VkMemoryPropertyFlags(0)})
    for (std::uint32_t t = 0; t < m.memoryTypeCount; ++t)
      if ((bits & (1u << t)) && (m.memoryTypes[t].propertyFlags & want) == want) return t;
  throw DeviceError("no memory type for the vk-raster attachments");
}

}  // namespace

VkRasterDevice::VkRasterDevice(int device_index, bool validation)
    : HeadlessDevice("raster-oracle vk-raster", device_index, validation, "run the vk-raster backend",
                     VK_QUEUE_GRAPHICS_BIT, unsuitable_reason) {
  std::vector<const char*> extensions;
  VkPhysicalDeviceLineRasterizationFeaturesEXT lines{};
  lines.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT;
  VkPhysicalDeviceFeatures2 features{};
  features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  if (has_device_extension(physical_device(), VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME)) {
    features.pNext = &lines;
    vkGetPhysicalDeviceFeatures2(physical_device(), &features);
    bresenham_ = lines.bresenhamLines == VK_TRUE;
  }
  VkPhysicalDeviceLineRasterizationFeaturesEXT enable_lines{};
  enable_lines.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT;
  enable_lines.bresenhamLines = VK_TRUE;
  VkPhysicalDeviceFeatures2 enable{};
  enable.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  enable.features.shaderInt64 = VK_TRUE;
  enable.features.geometryShader = VK_TRUE;
  enable.features.independentBlend = VK_TRUE;
  if (bresenham_) {
    extensions.push_back(VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME);
    enable.pNext = &enable_lines;
  }
  create_logical_device(extensions, &enable);
}

VkRasterPipelines::VkRasterPipelines(const VkRasterDevice& d, bool no_flip) : d_(d), no_flip_(no_flip) {
  VkDevice dev = d.device();
  try {
    // Colour, id and texel (R32_UINT) and depth, cleared at the start, read back by copies.
    std::array<VkAttachmentDescription, ATT_COUNT> att{};
    for (int i = 0; i < ATT_COUNT; ++i) {
      att[i].format = i == ATT_DEPTH ? VKR_DEPTH_FORMAT : VKR_ID_FORMAT;
      att[i].samples = VK_SAMPLE_COUNT_1_BIT;
      att[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      att[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      att[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
      att[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      att[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      att[i].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    }
    const VkAttachmentReference colour_refs[3] = {{ATT_COLOUR, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                  {ATT_ID, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                  {ATT_TEXEL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
    const VkAttachmentReference depth_ref{ATT_DEPTH, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 3;
    subpass.pColorAttachments = colour_refs;
    subpass.pDepthStencilAttachment = &depth_ref;
    const VkPipelineStageFlags attach_stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                               VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                               VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags attach_writes = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    // The last frame's copies before this frame's clears; this frame's writes before its copies.
    const VkSubpassDependency deps[2] = {
        {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, attach_stages, VK_ACCESS_TRANSFER_READ_BIT,
         attach_writes | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0},
        {0, VK_SUBPASS_EXTERNAL, attach_stages, VK_PIPELINE_STAGE_TRANSFER_BIT, attach_writes, VK_ACCESS_TRANSFER_READ_BIT, 0}};
    VkRenderPassCreateInfo rp{};
    rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    rp.attachmentCount = ATT_COUNT;
    rp.pAttachments = att.data();
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    rp.dependencyCount = 2;
    rp.pDependencies = deps;
    VK_CHECK(vkCreateRenderPass(dev, &rp, nullptr, &render_pass));

    const VkDescriptorSetLayoutBinding bindings[2] = {
        {VKR_BINDING_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {VKR_BINDING_FACETED, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo set_info{};
    set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_info.bindingCount = 2;
    set_info.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &set_info, nullptr, &set_layout_));
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(VkRasterPush)};
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout_;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(dev, &layout_info, nullptr, &layout));
    const VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
    VkDescriptorPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &pool_size;
    VK_CHECK(vkCreateDescriptorPool(dev, &pool_info, nullptr, &pool_));
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &set_layout_;
    VK_CHECK(vkAllocateDescriptorSets(dev, &alloc, &set));
  } catch (...) {
    release();
    throw;
  }
}

VkRasterPipelines::~VkRasterPipelines() { release(); }

void VkRasterPipelines::release() {
  VkDevice dev = d_.device();
  destroy_attachments();
  for (auto& [key, p] : pipelines_) vkDestroyPipeline(dev, p, nullptr);
  pipelines_.clear();
  for (auto& [name, m] : modules_) vkDestroyShaderModule(dev, m, nullptr);
  modules_.clear();
  if (pool_) vkDestroyDescriptorPool(dev, pool_, nullptr);
  if (layout) vkDestroyPipelineLayout(dev, layout, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
  if (render_pass) vkDestroyRenderPass(dev, render_pass, nullptr);
  pool_ = VK_NULL_HANDLE, layout = VK_NULL_HANDLE, set_layout_ = VK_NULL_HANDLE, render_pass = VK_NULL_HANDLE;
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

  // Contract: front-facing = counter-clockwise in the y-up window. After the y flip the same
  // triangle is counter-clockwise as Vulkan measures it (its area formula has the minus sign of
  // a y-down frame), so COUNTER_CLOCKWISE is front and BACK culls what the contract culls.
  VkPipelineRasterizationLineStateCreateInfoEXT line_state{};
  line_state.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT;
  line_state.lineRasterizationMode = VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT;
  VkPipelineRasterizationStateCreateInfo raster{};
  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.pNext = wire && d_.bresenham_lines() ? &line_state : nullptr;
  raster.depthClampEnable = VK_FALSE;  // z clipped to [0,1], the contract's near/far planes
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = wire ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;  // the host picks the outlines
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  if (no_flip_) raster.frontFace = VK_FRONT_FACE_CLOCKWISE;  // test only: without the flip the winding reverses
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{};
  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  depth.depthTestEnable = pass == VkRasterPass::wire_colour ? VK_FALSE : VK_TRUE;
  depth.depthWriteEnable = depth.depthTestEnable;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;  // strictly less: the earlier triangle wins a tie
  // Triangles write all three; the wireframe's colour pass only colour, its id pass only the id.
  std::array<VkPipelineColorBlendAttachmentState, 3> blend{};
  for (int i = 0; i < 3; ++i) {
    const bool on = pass == VkRasterPass::triangles || (pass == VkRasterPass::wire_colour ? i == ATT_COLOUR : i == ATT_ID);
    blend[i].colorWriteMask = on ? VK_COLOR_COMPONENT_R_BIT : 0;
  }
  VkPipelineColorBlendStateCreateInfo blend_state{};
  blend_state.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  blend_state.attachmentCount = 3;
  blend_state.pAttachments = blend.data();
  const VkDynamicState dynamic_states[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{};
  dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend_state;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  info.renderPass = render_pass;
  VK_CHECK(vkCreateGraphicsPipelines(d_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &p));
  return p;
}

void VkRasterPipelines::destroy_attachments() {
  VkDevice dev = d_.device();
  if (framebuffer) vkDestroyFramebuffer(dev, framebuffer, nullptr);
  framebuffer = VK_NULL_HANDLE;
  for (VkRasterImage& i : images) {
    if (i.view) vkDestroyImageView(dev, i.view, nullptr);
    if (i.image) vkDestroyImage(dev, i.image, nullptr);
    if (i.memory) vkFreeMemory(dev, i.memory, nullptr);
    i = VkRasterImage{};
  }
  width = height = 0;
}

void VkRasterPipelines::ensure_size(int w, int h) {
  if (w == width && h == height) return;
  destroy_attachments();
  try {
    create_attachments(w, h);
  } catch (...) {
    destroy_attachments();
    throw;
  }
}

void VkRasterPipelines::create_attachments(int w, int h) {
  VkDevice dev = d_.device();
  std::array<VkImageView, ATT_COUNT> views{};
  for (int a = 0; a < ATT_COUNT; ++a) {
    const bool depth = a == ATT_DEPTH;
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = depth ? VKR_DEPTH_FORMAT : VKR_ID_FORMAT;
    info.extent = {std::uint32_t(w), std::uint32_t(h), 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = (depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkRasterImage& img = images[a];
    VK_CHECK(vkCreateImage(dev, &info, nullptr, &img.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, img.image, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = memory_type(d_.memory_properties(), req.memoryTypeBits);
    VK_CHECK(vkAllocateMemory(dev, &alloc, nullptr, &img.memory));
    VK_CHECK(vkBindImageMemory(dev, img.image, img.memory, 0));
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = img.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = info.format;
    view.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
    VK_CHECK(vkCreateImageView(dev, &view, nullptr, &img.view));
    views[a] = img.view;
  }
  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = render_pass;
  fb.attachmentCount = ATT_COUNT;
  fb.pAttachments = views.data();
  fb.width = std::uint32_t(w);
  fb.height = std::uint32_t(h);
  fb.layers = 1;
  VK_CHECK(vkCreateFramebuffer(dev, &fb, nullptr, &framebuffer));
  width = w, height = h;
}

void VkRasterPipelines::bind_storage(const MappedBuffer& texels, const MappedBuffer& faceted) {
  const VkDescriptorBufferInfo infos[2] = {{texels.buffer, 0, VK_WHOLE_SIZE}, {faceted.buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[2]{};
  for (std::uint32_t i = 0; i < 2; ++i)
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set, i, 0, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                 nullptr, &infos[i], nullptr};
  vkUpdateDescriptorSets(d_.device(), 2, writes, 0, nullptr);
}

}  // namespace ro::gpu
