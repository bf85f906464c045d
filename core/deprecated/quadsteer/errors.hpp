// Deprecated header (0.4): include "quadsteer/io/errors.hpp" instead; this path forwards to it until 0.5 removes it.
#pragma once

#include "quadsteer/io/errors.hpp"
