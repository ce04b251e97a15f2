#include "viewer/view_page.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wbp::viewer {

// Compiled in from viewer/page/ by cmake/embed_files.cmake.
extern const char kViewHtmlTemplate[];
extern const char kViewScript[];

namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::runtime_error(path +
                             ": cannot read three.js (Debian package libjs-three; set another "
                             "folder with --three-dir)");
  }
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Script text that can sit inside <script>...</script>: "</script" would end the element early
// ("<\/" means "</" in JavaScript strings and regular expressions and in JSON strings).
std::string ScriptSafe(std::string text) {
  for (std::size_t at = text.find("</script"); at != std::string::npos;
       at = text.find("</script", at + 3)) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

void Replace(std::string& page, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("view page template lacks " + marker);
  page.replace(at, marker.size(), text);
}

}  // namespace

std::string DefaultThreeJsDir() { return WBP_THREE_JS_DIR; }

std::string ViewPageHtml(const nlohmann::json& data, const std::string& three_dir) {
  std::string page = kViewHtmlTemplate;
  // Each marker is replaced once; none occurs in the inlined texts.
  Replace(page, "/*@WBP_THREE@*/", ScriptSafe(ReadFile(three_dir + "/three.min.js")));
  Replace(page, "/*@WBP_ORBIT@*/",
          ScriptSafe(ReadFile(three_dir + "/examples/js/controls/OrbitControls.js")));
  Replace(page, "/*@WBP_APP@*/", ScriptSafe(kViewScript));
  Replace(page, "/*@WBP_DATA@*/", ScriptSafe(data.dump()));
  return page;
}

}  // namespace wbp::viewer
