#include <fourveo/ui/channel_style.h>

#include <QCoreApplication>

namespace fourveo::ui {

namespace {

const char *const kContext = "fourveo::ui::Channels";

// The English labels, in Channel order; lupdate reads them through QT_TRANSLATE_NOOP.
const char *const kLabels[doc::kChannelCount] = {
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Translate X"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Translate Y"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Translate Z"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Translate W"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate XY"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate XZ"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate XW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate YZ"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate YW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Rotate ZW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Scale X"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Scale Y"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Scale Z"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Scale W"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear XY"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear XZ"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear XW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear YZ"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear YW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Shear ZW"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Visibility"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Color R"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Color G"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Color B"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Color A"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Display Mode"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Projected Marker"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Eye Distance"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Pole Vector X"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Pole Vector Y"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Pole Vector Z"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "Pole Vector W"),
    QT_TRANSLATE_NOOP("fourveo::ui::Channels", "IK Blend"),
};

const QColor kRed(230, 70, 70), kGreen(90, 200, 90), kBlue(80, 130, 240), kYellow(230, 200, 60),
    kCyan(70, 210, 220), kMagenta(215, 90, 215), kGrey(170, 170, 170);

} // namespace

QString channelLabel(doc::Channel channel) {
    return QCoreApplication::translate(kContext, kLabels[doc::channelIndex(channel)]);
}

QColor channelColor(doc::Channel channel) {
    using C = doc::Channel;
    switch (channel) {
    case C::Tx:
    case C::Sx:
    case C::Ryz:
    case C::Hyz:
    case C::ColorR:
    case C::PoleVectorX:
        return kRed;
    case C::Ty:
    case C::Sy:
    case C::Rxz:
    case C::Hxz:
    case C::ColorG:
    case C::PoleVectorY:
        return kGreen;
    case C::Tz:
    case C::Sz:
    case C::Rxy:
    case C::Hxy:
    case C::ColorB:
    case C::PoleVectorZ:
        return kBlue;
    case C::Tw:
    case C::Sw:
    case C::Rxw:
    case C::Hxw:
    case C::PoleVectorW:
        return kYellow;
    case C::Rzw:
    case C::Hzw:
        return kCyan;
    case C::Ryw:
    case C::Hyw:
        return kMagenta;
    case C::Visibility:
    case C::ColorA:
    case C::DisplayMode:
    case C::Marker:
    case C::EyeDistance:
    case C::IkBlend:
        return kGrey;
    }
    return kGrey;
}

} // namespace fourveo::ui
