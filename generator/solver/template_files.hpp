#pragma once
// The solver templates (templates/qp, templates/sqp) compiled into the generator, so that
// `loong generate` writes a self-contained folder wherever it runs (cmake/EmbedTemplates.cmake).
#include <string_view>
#include <vector>

namespace loong::templates {

struct TemplateFile {
  std::string_view name;  // file name in the generated folder
  std::string_view text;  // verbatim content
};

const std::vector<TemplateFile>& template_files();

}  // namespace loong::templates
