#include "svg_icon_engine.h"

#include <QApplication>
#include <QIconEngine>
#include <QPainter>
#include <QPixmap>
#include <QPixmapCache>
#include <QStyle>
#include <QStyleOption>
#include <QSvgRenderer>

namespace fourveo::studio {

namespace {

class SvgIconEngine final : public QIconEngine {
public:
    explicit SvgIconEngine(const QString &path)
        : m_path(path) {}

    void paint(QPainter *painter, const QRect &rect, QIcon::Mode mode,
               QIcon::State state) override {
        const qreal ratio = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
        QPixmap image = pixmap(rect.size() * ratio, mode, state);
        image.setDevicePixelRatio(ratio);
        painter->drawPixmap(rect.topLeft(), image);
    }

    QPixmap pixmap(const QSize &size, QIcon::Mode mode, QIcon::State) override {
        const QString key = QStringLiteral("fourveo-svg-icon:%1:%2x%3:%4")
                                .arg(m_path)
                                .arg(size.width())
                                .arg(size.height())
                                .arg(int(mode));
        QPixmap image;
        if (QPixmapCache::find(key, &image))
            return image;
        image = QPixmap(size);
        image.fill(Qt::transparent);
        QSvgRenderer renderer(m_path);
        if (renderer.isValid()) {
            // Fitted into the square the widget asked for, keeping the drawing's proportions.
            QSizeF drawn = renderer.defaultSize();
            drawn.scale(size, Qt::KeepAspectRatio);
            const QPointF corner((size.width() - drawn.width()) / 2,
                                 (size.height() - drawn.height()) / 2);
            QPainter painter(&image);
            renderer.render(&painter, QRectF(corner, drawn));
        }
        if (mode != QIcon::Normal && qApp) {
            QStyleOption option;
            image = QApplication::style()->generatedIconPixmap(mode, image, &option);
        }
        QPixmapCache::insert(key, image);
        return image;
    }

    QIconEngine *clone() const override { return new SvgIconEngine(m_path); }

private:
    QString m_path;
};

} // namespace

QIcon svgIcon(const QString &path) {
    return QIcon(new SvgIconEngine(path));
}

} // namespace fourveo::studio
