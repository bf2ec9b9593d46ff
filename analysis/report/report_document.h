#pragma once
// One report, two renderings: the content of a study report is built once as a
// Document (headings, paragraphs, tables, figures, lists) and written to Markdown and to
// self-contained HTML by two small writers, so the two can never say different things.
//
// Text is plain UTF-8; a paragraph may hold `code` spans (between backticks). Each writer
// escapes for its own format: HTML escapes & < > " in all text, Markdown escapes the
// characters that would start markup in table cells and list items. Figures are a PNG
// file name (Markdown links it) and SVG bytes (HTML embeds them as an <img> data URI, so
// two cairo figures never share glyph ids, and scales them to the page's width).

#include <string>
#include <vector>

namespace facestudy::report {

struct DocTable {
  std::vector<std::string> header;             // C names
  std::vector<std::vector<std::string>> rows;  // R x C cells
  std::vector<bool> highlight;                 // R (may be shorter): row is significant
};

struct DocFigure {
  std::string png_file;  // beside report.md, e.g. "figure6.png"
  std::string svg;       // the figure as a standalone SVG document
  std::string caption;
};

struct DocBlock {
  enum class Kind { kHeading, kParagraph, kTable, kFigure, kList } kind = Kind::kParagraph;
  std::string text;                // heading or paragraph
  DocTable table;                  // kTable
  DocFigure figure;                // kFigure
  std::vector<std::string> items;  // kList
};

class Document {
 public:
  explicit Document(std::string title) : title_(std::move(title)) {}
  void Heading(const std::string& text);  // a section (the title is the only level-1)
  void Paragraph(const std::string& text);
  void Table(DocTable table);
  void Figure(DocFigure figure);
  void List(std::vector<std::string> items);

  const std::string& title() const { return title_; }
  const std::vector<DocBlock>& blocks() const { return blocks_; }

 private:
  std::string title_;
  std::vector<DocBlock> blocks_;
};

std::string ToMarkdown(const Document& doc);
std::string ToHtml(const Document& doc);

// & < > " as entities.
std::string EscapeHtml(const std::string& text);
// Standard base64 (RFC 4648) with padding.
std::string Base64(const std::string& bytes);

}  // namespace facestudy::report
