// The prompt read to the participants, in the largest type that fits: word-wrapped, the font
// scaled down (never below a floor) until the whole text fits the widget, so no session state
// and no window size cuts it off. Rich text (the cell in bold, then the instruction).
#pragma once

#include <QString>
#include <QTextDocument>
#include <QWidget>

namespace pairlab::studio {

class PromptView : public QWidget {
  Q_OBJECT
 public:
  explicit PromptView(QWidget* parent = nullptr);

  void setHtml(const QString& html);
  void clear() { setHtml({}); }
  QString html() const { return html_; }
  QString plainText() const;

  // The point size chosen at the current size, and whether the text fits at it (false only
  // when even the floor's size does not fit: the layout gave the prompt too little room).
  double fittedPointSize() const;
  bool textFits() const;

  QSize sizeHint() const override { return {360, 160}; }
  QSize minimumSizeHint() const override { return {200, 90}; }

  static constexpr double kMaxPointSize = 34.0;
  static constexpr double kMinPointSize = 12.0;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fit() const;
  double heightAt(double point_size) const;

  QString html_;
  mutable QTextDocument document_;
  mutable double fitted_ = kMaxPointSize;
  mutable bool fits_ = true;
  mutable bool stale_ = true;
};

}  // namespace pairlab::studio
