#include "hoikit/geometry/rotation.h"

#include <gtest/gtest.h>
