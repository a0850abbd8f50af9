// The page's stylesheet and scripts: web/report/*.css|js of the repository, turned
// into these functions at build time (cmake/embed_text.cmake), so the report needs no
// file beside it and no network.
#pragma once

#include <string_view>

namespace hoikit {

std::string_view ReportCss();      // web/report/report.css
std::string_view ReportJs();       // web/report/report.js: the page's self-check
std::string_view ReportSceneJs();  // web/report/scene.js: the WebGL 3D view

}  // namespace hoikit
