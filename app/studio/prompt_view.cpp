#include "app/studio/prompt_view.h"

#include <QPainter>
#include <QResizeEvent>

namespace pairlab::studio {

PromptView::PromptView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("promptLabel"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  document_.setDocumentMargin(4);
}

void PromptView::setHtml(const QString& html) {
  if (html == html_) return;
  html_ = html;
  stale_ = true;
  update();
}

QString PromptView::plainText() const {
  QTextDocument doc;
  doc.setHtml(html_);
  return doc.toPlainText();
}

double PromptView::heightAt(double point_size) const {
  QFont font = this->font();
  font.setPointSizeF(point_size);
  document_.setDefaultFont(font);
  document_.setHtml(html_);
  document_.setTextWidth(width());
  // A word longer than the line makes the document wider than asked: that does not fit either.
  if (document_.idealWidth() > width() + 0.5) return 1e9;
  return document_.size().height();
}

void PromptView::fit() const {
  if (!stale_) return;
  stale_ = false;
  // Halving the interval 10 times lands within 0.03 pt of the largest size that fits.
  double lo = kMinPointSize, hi = kMaxPointSize;
  if (heightAt(hi) <= height()) {
    lo = hi;
  } else {
    for (int i = 0; i < 10; ++i) {
      const double mid = (lo + hi) / 2;
      (heightAt(mid) <= height() ? lo : hi) = mid;
    }
  }
  fitted_ = lo;
  fits_ = heightAt(lo) <= height();
}

double PromptView::fittedPointSize() const {
  fit();
  return fitted_;
}

bool PromptView::textFits() const {
  fit();
  return fits_;
}

void PromptView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  stale_ = true;
}

void PromptView::paintEvent(QPaintEvent*) {
  fit();
  heightAt(fitted_);
  QPainter painter(this);
  painter.setClipRect(rect());
  document_.drawContents(&painter, QRectF(rect()));
}

}  // namespace pairlab::studio
