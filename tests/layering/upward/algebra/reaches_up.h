// Layering.UpwardIncludeIsRefused: algebra/ may not include spec/.
#pragma once
#include "spec/loaded.h"
