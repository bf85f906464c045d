// Deprecated header (0.4): include "quadsteer/search/planner_config.hpp" instead; this path forwards to it until 0.5 removes it.
#pragma once

#include "quadsteer/search/planner_config.hpp"
