// The page's assets, embedded into the binary at build time (cmake/FoglabEmbed.cmake generates their definitions):
// uPlot's minified IIFE build and CSS from node_modules/uplot/dist (npm ci of package-lock.json), and the
// report's own renderer and style from src/foglab/report/. The binary reads no file at run time.
#pragma once

#include <string_view>

namespace foglab::report_assets {

extern const std::string_view uplot_js;
extern const std::string_view uplot_css;
extern const std::string_view page_js;
extern const std::string_view page_css;

}  // namespace foglab::report_assets
