#pragma once
/// @file
/// Assembling a `wbp view` page: one HTML file with everything inlined, so that it opens
/// offline from disk with no server: three.js r111 and its OrbitControls (read from Debian's
/// libjs-three folder when the page is written; never a CDN), the page's own script and style
/// (compiled into wbp from viewer/page/), and the view data (viewer/view_data.h) as JSON.

#include <nlohmann/json.hpp>
#include <string>

namespace wbp::viewer {

/// libjs-three's folder configured at build time (WBP_THREE_JS_DIR, by default
/// /usr/share/javascript/three).
std::string DefaultThreeJsDir();

/// The page's HTML text for `data`. `three_dir` holds three.min.js and
/// examples/js/controls/OrbitControls.js.
/// @throws std::runtime_error naming the file if a three.js file cannot be read.
std::string ViewPageHtml(const nlohmann::json& data, const std::string& three_dir);

}  // namespace wbp::viewer
