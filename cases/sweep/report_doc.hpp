// A small document model for the sweep report, written out as Markdown
// (images linked as images/FILE) and as one self-contained HTML page (the
// PNGs embedded as base64 data URIs). Owned values.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rw::sweep {

struct ReportBlock {
  enum class Kind { kHeading, kParagraph, kBullets, kTable, kImage } kind = Kind::kParagraph;
  int level = 2;                                  // heading level
  std::string text;                               // heading, paragraph, image caption
  std::vector<std::string> items;                 // bullets
  std::vector<std::vector<std::string>> rows;     // table: rows[0] is the header
  std::string image;                              // file name inside the images folder
};

struct ReportDoc {
  std::vector<ReportBlock> blocks;

  void heading(std::string text, int level = 2) { blocks.push_back({ReportBlock::Kind::kHeading, level, std::move(text), {}, {}, {}}); }
  void paragraph(std::string text) { blocks.push_back({ReportBlock::Kind::kParagraph, 0, std::move(text), {}, {}, {}}); }
  void bullets(std::vector<std::string> items) { blocks.push_back({ReportBlock::Kind::kBullets, 0, {}, std::move(items), {}, {}}); }
  void table(std::vector<std::vector<std::string>> rows) { blocks.push_back({ReportBlock::Kind::kTable, 0, {}, {}, std::move(rows), {}}); }
  void image(std::string file, std::string caption) {
    blocks.push_back({ReportBlock::Kind::kImage, 0, std::move(caption), {}, {}, std::move(file)});
  }
};

std::string to_markdown(const ReportDoc& doc);

// Throws std::runtime_error naming an image file that cannot be read.
std::string to_html(const ReportDoc& doc, const std::string& title, const std::filesystem::path& images_dir);

std::string base64(const std::string& bytes);

}  // namespace rw::sweep
