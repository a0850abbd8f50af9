#include "hoikit/pipeline/drawing_names.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hoikit {
namespace {

using ::testing::ElementsAre;

TEST(StillImageDrawingNames, OneDrawingPerImageEvenWhenStemsAreShared) {
  EXPECT_THAT(StillImageDrawingNames({"d/a.jpg", "d/b.png", "d/c"}),
              ElementsAre("a.png", "b.png", "c.png"));
  // x.jpg and x.png no longer write the same x.png.
  EXPECT_THAT(StillImageDrawingNames({"d/x.jpg", "d/x.png"}),
              ElementsAre("x_jpg.png", "x_png.png"));
  // A told-apart name that another image already has gets a number.
  EXPECT_THAT(StillImageDrawingNames({"d/x_jpg.png", "d/x.jpg", "d/x.png"}),
              ElementsAre("x_jpg.png", "x_jpg_2.png", "x_png.png"));
}

}  // namespace
}  // namespace hoikit
