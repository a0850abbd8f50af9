#include "hoikit/geometry/triangulation.h"

#include <gtest/gtest.h>
