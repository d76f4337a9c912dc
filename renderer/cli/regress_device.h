// The device key a regress run looks goldens up by (regress/device_goldens.h).
#pragma once

#include "regress/device_goldens.h"

namespace vkphong::cli {

// VKPHONG_REGRESS_DEVICE=DRIVER[@VERSION] when set: a simulated device, for
// tests of per-device goldens (the renders still come from the real device).
// Else the device a render chooses, by the same code (vk::Context, without
// the validation layer: a few ms on lavapipe), its driver's name and info from
// VkPhysicalDeviceDriverProperties. No device is not an error here: the key
// is then unknown (source "none", the reason in `note`) and the renders will
// say what is wrong. Error(Usage) for a malformed VKPHONG_REGRESS_DEVICE.
regress::DeviceKey regress_device_key();

}  // namespace vkphong::cli
