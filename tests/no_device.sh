# Sourced by the shell tests: the one reason a device test may skip (exit 77,
# ctest's skip) instead of fail. These are the messages renderer/vk/context.cpp
# raises when this machine has no usable Vulkan driver, device or validation
# layer; anything else (a validation message, VK_ERROR_DEVICE_LOST, a crash)
# is a failure.
NO_VULKAN_DEVICE='^vkphong: error: (no Vulkan device found|no Vulkan 1\.3 device found|no usable Vulkan driver|validation requested but VK_LAYER_KHRONOS_validation is not installed)'

# skip_if_no_device FILE: exit 77 when FILE (a failed command's stderr) says there is no device.
skip_if_no_device() {
  if grep -qE "$NO_VULKAN_DEVICE" "$1"; then
    echo "SKIP: no usable Vulkan device: $(grep -m1 -E "$NO_VULKAN_DEVICE" "$1")"
    exit 77
  fi
}
