#include "hoikit/geometry/procrustes.h"

#include <gtest/gtest.h>
