#include "vk/context.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "util/error.h"
#include "vk/check.h"

namespace vkphong::vk {
namespace {

// What to do when no driver loads. Under an address-space limit (ulimit -v) the
// loader cannot map lavapipe (LLVM alone maps hundreds of MiB), which looks to
// it like no driver at all: say that instead of sending the user to apt.
std::string driver_hint() {
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
    return "the address-space limit (ulimit -v) of " + std::to_string(as.rlim_cur >> 20) +
           " MiB is the likely cause: the driver cannot be mapped; raise it, else install mesa-vulkan-drivers";
  return "install mesa-vulkan-drivers or check VK_DRIVER_FILES";
}

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool layer_available(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

VkPhysicalDevice choose_device(VkInstance instance, VkPhysicalDeviceType preferred) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  VkPhysicalDevice fallback = VK_NULL_HANDLE;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) continue;  // dynamic rendering, synchronization2
    if (p.deviceType == preferred) return d;
    if (fallback == VK_NULL_HANDLE) fallback = d;
  }
  if (fallback == VK_NULL_HANDLE)
    fail(ErrorKind::Device, devices.empty()
                                ? "no Vulkan device found (is mesa-vulkan-drivers installed?)"
                                : "no Vulkan 1.3 device found");
  return fallback;
}

// With no driver chosen by the user, point the loader at lavapipe alone: the
// CPU device is the one vkphong picks anyway, and not loading the other ICDs
// saves about 11 ms of every process (docs/performance.md).
void prefer_lavapipe_manifest(VkPhysicalDeviceType preferred) {
  if (preferred != VK_PHYSICAL_DEVICE_TYPE_CPU) return;
  if (std::getenv("VK_DRIVER_FILES") || std::getenv("VK_ICD_FILENAMES") || std::getenv("VK_ADD_DRIVER_FILES")) return;
  for (const char* manifest : {"/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", "/usr/share/vulkan/icd.d/lvp_icd.aarch64.json"})
    if (std::FILE* f = std::fopen(manifest, "r")) {
      std::fclose(f);
      setenv("VK_DRIVER_FILES", manifest, 0);
      return;
    }
}

uint32_t graphics_queue_family(VkPhysicalDevice device) {
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
  for (uint32_t i = 0; i < family_count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
  fail(ErrorKind::Device, "the Vulkan device has no graphics queue");
}

}  // namespace

bool ContextOptions::validation_requested_by_environment() {
  const char* v = std::getenv("VKPHONG_VALIDATION");
  return v != nullptr && std::strcmp(v, "0") != 0 && *v != '\0';
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
  static_cast<ValidationLog*>(user)->add(data->pMessage ? data->pMessage : "(no text)");
  return VK_FALSE;
}

Context::Context(const ContextOptions& options) {
  // Mesa prints a conformance banner on stderr for every lavapipe instance; the
  // command line promises one line per error, so silence it (unless the user set it).
  setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);
  prefer_lavapipe_manifest(options.preferred_type);
  create_instance(options.validation);
  physical_device_ = choose_device(instance_.get(), options.preferred_type);
  read_properties();
  const uint32_t queue_family = graphics_queue_family(physical_device_);
  create_device(queue_family);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queue_family;
  VK_CHECK(vkCreateCommandPool(device(), &pci, nullptr, command_pool_.put({device()})));
}

// The instance, with the validation layer and its messenger when asked for.
void Context::create_instance(bool validation) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vkphong";
  app.pEngineName = "vkphong";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType =
      VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &Context::on_message;
  messenger_info.pUserData = log_.get();
  if (validation) {
    if (!layer_available(kValidationLayer))
      fail(ErrorKind::Device, "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                              "(Debian package vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = uint32_t(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  if (validation) ici.pNext = &messenger_info;  // also catch instance creation messages
  VkResult r = vkCreateInstance(&ici, nullptr, instance_.put({}));
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    fail(ErrorKind::Device, std::string("no usable Vulkan driver (") + result_name(r) + "); " + driver_hint());
  VK_CHECK(r);

  if (validation) {
    VkInstance instance = instance_.get();
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    VK_CHECK(create(instance, &messenger_info, nullptr, messenger_.put({instance, destroy})));
  }
}

void Context::read_properties() {
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(physical_device_, &props2);
  properties_ = props2.properties;
  driver_info_ = std::string(driver.driverName) + " " + driver.driverInfo;
}

// The features vkphong needs (geometry shaders, dynamic rendering, sync2) and
// the optional ones the device has (fp16, fp64, statistics, independent blend).
void Context::create_device(uint32_t queue_family) {
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical_device_, &supported);
  VkPhysicalDeviceVulkan12Features supported12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  query.pNext = &supported12;
  vkGetPhysicalDeviceFeatures2(physical_device_, &query);
  float16_ = supported12.shaderFloat16;
  float64_ = supported.shaderFloat64;
  pipeline_statistics_ = supported.pipelineStatisticsQuery;

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  f13.maintenance4 = VK_TRUE;  // SPIR-V 1.6 compute shaders (reduced-normals) declare LocalSizeId
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.pNext = &f13;
  f12.shaderFloat16 = supported12.shaderFloat16;  // --precision fp16
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f12;
  // gl_PrimitiveID in fragment shaders (the face-normal fallback) needs geometryShader.
  if (!supported.geometryShader)
    fail(ErrorKind::Device, std::string("device ") + properties_.deviceName + " lacks geometryShader");
  features.features.geometryShader = VK_TRUE;
  features.features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
  features.features.shaderFloat64 = supported.shaderFloat64;  // --precision fp64
  // BLEND with --aov: the normal/depth attachment is not blended (or written).
  features.features.independentBlend = supported.independentBlend;
  independent_blend_ = supported.independentBlend;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = queue_family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &features;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  VK_CHECK(vkCreateDevice(physical_device_, &dci, nullptr, device_.put({})));
  vkGetDeviceQueue(device(), queue_family, 0, &queue_);
}

Context::~Context() = default;

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  fail(ErrorKind::Device, "no Vulkan memory type with the required properties");
}

UniqueCommandBuffer Context::begin_one_time() const {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = command_pool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  UniqueCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device(), &ai, cmd.put({device(), command_pool()})));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd.get(), &bi));
  return cmd;
}

void Context::end_and_wait(VkCommandBuffer cmd) const {
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  UniqueFence fence;
  VK_CHECK(vkCreateFence(device(), &fci, nullptr, fence.put({device()})));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence.get()));
  VK_CHECK(vkWaitForFences(device(), 1, fence.address(), VK_TRUE, UINT64_MAX));
}

}  // namespace vkphong::vk
