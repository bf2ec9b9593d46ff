#include "analysis/report/report_document.h"

#include <cctype>

namespace facestudy::report {

namespace {

// Markdown inside a table cell or a list item: markup characters escaped, line breaks
// folded into spaces.
std::string EscapeMarkdown(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      out += ' ';
      continue;
    }
    // '<' starts markup only before a tag name, '/' or '!' ("< .001" stays as it is).
    const bool tag = c == '<' && i + 1 < text.size() &&
                     (std::isalpha(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '/' ||
                      text[i + 1] == '!');
    if (tag || std::string("\\`*_|").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

// A paragraph for HTML: escaped, with `code` spans as <code>.
std::string HtmlParagraph(const std::string& text) {
  std::string out;
  bool code = false;
  size_t start = 0;
  for (size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == '`') {
      out += EscapeHtml(text.substr(start, i - start));
      if (i < text.size()) out += (code = !code) ? "<code>" : "</code>";
      start = i + 1;
    }
  if (code) out += "</code>";
  return out;
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',sans-serif;max-width:980px;margin:2em auto;padding:0 1em;"
    "color:#222}"
    "table{border-collapse:collapse;margin:1em 0}"
    "td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    "th{background:#f3f3f3}.sig{background:#e4f0fb}li{color:#7a4a00}"
    "figure{margin:1em 0}figure img{display:block;max-width:100%;height:auto}"
    "code{background:#f3f3f3;padding:0 3px}";

}  // namespace

void Document::Heading(const std::string& text) {
  blocks_.push_back({DocBlock::Kind::kHeading, text, {}, {}, {}});
}
void Document::Paragraph(const std::string& text) {
  blocks_.push_back({DocBlock::Kind::kParagraph, text, {}, {}, {}});
}
void Document::Table(DocTable table) {
  blocks_.push_back({DocBlock::Kind::kTable, {}, std::move(table), {}, {}});
}
void Document::Figure(DocFigure figure) {
  blocks_.push_back({DocBlock::Kind::kFigure, {}, {}, std::move(figure), {}});
}
void Document::List(std::vector<std::string> items) {
  blocks_.push_back({DocBlock::Kind::kList, {}, {}, {}, std::move(items)});
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string Base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  auto byte = [&](size_t k) { return static_cast<unsigned>(static_cast<unsigned char>(in[k])); };
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i < in.size()) {
    unsigned v = byte(i) << 16;
    if (i + 1 < in.size()) v |= byte(i + 1) << 8;
    out += t[v >> 18], out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string ToMarkdown(const Document& doc) {
  std::string o = "# " + doc.title() + "\n";
  for (const DocBlock& b : doc.blocks()) {
    o += "\n";
    switch (b.kind) {
      case DocBlock::Kind::kHeading:
        o += "## " + b.text + "\n";
        break;
      case DocBlock::Kind::kParagraph:
        o += b.text + "\n";
        break;
      case DocBlock::Kind::kFigure:
        o += "![" + EscapeMarkdown(b.figure.caption) + "](" + b.figure.png_file + ")\n";
        break;
      case DocBlock::Kind::kList:
        for (const auto& item : b.items) o += "- " + EscapeMarkdown(item) + "\n";
        break;
      case DocBlock::Kind::kTable: {
        const DocTable& t = b.table;
        auto row = [&](const std::vector<std::string>& cells, bool mark) {
          o += "|";
          for (size_t c = 0; c < cells.size(); ++c)
            o += " " + EscapeMarkdown(cells[c]) + (mark && c == 0 ? " \\*" : "") + " |";
          o += "\n";
        };
        row(t.header, false);
        o += "|";
        for (size_t c = 0; c < t.header.size(); ++c) o += "---|";
        o += "\n";
        for (size_t r = 0; r < t.rows.size(); ++r)
          row(t.rows[r], r < t.highlight.size() && t.highlight[r]);
        break;
      }
    }
  }
  return o;
}

std::string ToHtml(const Document& doc) {
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  o += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">";
  o += "<title>facestudy: " + EscapeHtml(doc.title()) + "</title>\n<style>" + kStyle +
       "</style></head><body>\n<h1>" + EscapeHtml(doc.title()) + "</h1>\n";
  for (const DocBlock& b : doc.blocks()) {
    switch (b.kind) {
      case DocBlock::Kind::kHeading:
        o += "<h2>" + EscapeHtml(b.text) + "</h2>\n";
        break;
      case DocBlock::Kind::kParagraph:
        o += "<p>" + HtmlParagraph(b.text) + "</p>\n";
        break;
      case DocBlock::Kind::kFigure:
        o += "<figure><img alt=\"" + EscapeHtml(b.figure.caption) +
             "\" src=\"data:image/svg+xml;base64," + Base64(b.figure.svg) + "\"><figcaption>" +
             EscapeHtml(b.figure.caption) + "</figcaption></figure>\n";
        break;
      case DocBlock::Kind::kList:
        o += "<ul>";
        for (const auto& item : b.items) o += "<li>" + EscapeHtml(item) + "</li>";
        o += "</ul>\n";
        break;
      case DocBlock::Kind::kTable: {
        const DocTable& t = b.table;
        o += "<table><tr>";
        for (const auto& h : t.header) o += "<th>" + EscapeHtml(h) + "</th>";
        o += "</tr>\n";
        for (size_t r = 0; r < t.rows.size(); ++r) {
          o += r < t.highlight.size() && t.highlight[r] ? "<tr class=\"sig\">" : "<tr>";
          for (const auto& c : t.rows[r]) o += "<td>" + EscapeHtml(c) + "</td>";
          o += "</tr>\n";
        }
        o += "</table>\n";
        break;
      }
    }
  }
  return o + "</body></html>\n";
}

}  // namespace facestudy::report
