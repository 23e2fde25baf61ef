#include "scene/yaml_document.hpp"

#include <sstream>

namespace centric::scene::detail {
namespace {

// Notes where documents start and ignores their content.
class DocumentStarts final : public YAML::EventHandler {
 public:
  int count = 0;
  YAML::Mark second;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YamlDocument load_yaml_document(const std::string& text) {
  YamlDocument doc;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  // At most two documents: a third call could be the endless loop above.
  if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
  doc.documents = starts.count;
  doc.second = starts.second;
  if (doc.documents > 0) doc.root = YAML::Load(text);
  return doc;
}

}  // namespace centric::scene::detail
