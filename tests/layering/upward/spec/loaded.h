// Layering.UpwardIncludeIsRefused: spec/ may include algebra/ (below it).
#pragma once
#include "algebra/reaches_up.h"
