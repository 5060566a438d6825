#include "cases/sweep/report_doc.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace rw::sweep {

namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string to_markdown(const ReportDoc& doc) {
  std::string s;
  for (const ReportBlock& b : doc.blocks) {
    switch (b.kind) {
      case ReportBlock::Kind::kHeading:
        s.append(static_cast<std::size_t>(b.level), '#');
        s += ' ';
        s += b.text;
        s += "\n\n";
        break;
      case ReportBlock::Kind::kParagraph: s += b.text + "\n\n"; break;
      case ReportBlock::Kind::kBullets:
        for (const std::string& i : b.items) s += "- " + i + "\n";
        s += "\n";
        break;
      case ReportBlock::Kind::kTable:
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
          s += "|";
          for (const std::string& c : b.rows[r]) {
            s += ' ';
            s += md_cell(c);
            s += " |";
          }
          s += "\n";
          if (r == 0) {
            s += "|";
            for (std::size_t c = 0; c < b.rows[0].size(); ++c) s += " --- |";
            s += "\n";
          }
        }
        s += "\n";
        break;
      case ReportBlock::Kind::kImage: s += "![" + b.text + "](images/" + b.image + ")\n\n*" + b.text + "*\n\n"; break;
    }
  }
  return s;
}

std::string to_html(const ReportDoc& doc, const std::string& title, const std::filesystem::path& images_dir) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
                  "</title>\n<style>\nbody{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;}\n"
                  "table{border-collapse:collapse;font-size:0.85em;}\ntd,th{border:1px solid #999;padding:2px 6px;}\n"
                  "th{background:#eee;}\nimg{max-width:100%;}\nfigcaption{font-style:italic;margin-bottom:1.5em;}\n"
                  "</style>\n</head>\n<body>\n";
  for (const ReportBlock& b : doc.blocks) {
    switch (b.kind) {
      case ReportBlock::Kind::kHeading: {
        const std::string level = std::to_string(b.level);
        s += "<h";
        s += level;
        s += '>';
        s += html_escape(b.text);
        s += "</h";
        s += level;
        s += ">\n";
        break;
      }
      case ReportBlock::Kind::kParagraph: s += "<p>" + html_escape(b.text) + "</p>\n"; break;
      case ReportBlock::Kind::kBullets:
        s += "<ul>\n";
        for (const std::string& i : b.items) s += "<li>" + html_escape(i) + "</li>\n";
        s += "</ul>\n";
        break;
      case ReportBlock::Kind::kTable:
        s += "<table>\n";
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
          const char* cell = r == 0 ? "th" : "td";
          s += "<tr>";
          for (const std::string& c : b.rows[r]) s += std::string("<") + cell + ">" + html_escape(c) + "</" + cell + ">";
          s += "</tr>\n";
        }
        s += "</table>\n";
        break;
      case ReportBlock::Kind::kImage: {
        const std::filesystem::path file = images_dir / b.image;
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error(file.string() + ": cannot read the picture for report.html");
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        s += "<figure><img alt=\"" + html_escape(b.text) + "\" src=\"data:image/png;base64," + base64(bytes) +
             "\"><figcaption>" + html_escape(b.text) + "</figcaption></figure>\n";
        break;
      }
    }
  }
  return s + "</body>\n</html>\n";
}

}  // namespace rw::sweep
