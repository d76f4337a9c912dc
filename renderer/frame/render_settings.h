// RenderSettings lives in shading/render_settings.h, below requirements/ and
// frame/ (both read it; renderer/sources.cmake's layers). This header keeps
// the old include working for branches written before the move.
#pragma once

#include "shading/render_settings.h"
