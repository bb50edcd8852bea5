// Channel labels and colours: the axis and plane colours of docs/architecture.md, and labels that
// match the document's English ones until a translation replaces them.
#include <fourveo/ui/channel_style.h>

#include <QtTest>

using namespace fourveo;
using doc::Channel;

class ChannelStyleTest : public QObject {
    Q_OBJECT
private slots:
    void untranslatedLabelsAreTheDocumentLabels() {
        for (int i = 0; i < doc::kChannelCount; ++i) {
            const Channel c = doc::channelAt(i);
            const auto label = doc::channelInfo(c).label;
            QCOMPARE(ui::channelLabel(c), QString::fromUtf8(label.data(), qsizetype(label.size())));
        }
    }
    void axesAndPlanesHaveTheDesignColours() {
        const QColor red = ui::channelColor(Channel::Tx), green = ui::channelColor(Channel::Ty),
                     blue = ui::channelColor(Channel::Tz), yellow = ui::channelColor(Channel::Tw);
        QVERIFY(red.red() > 200 && red.green() < 100);
        QVERIFY(green.green() > 180 && green.red() < 120);
        QVERIFY(blue.blue() > 200 && blue.red() < 100);
        QVERIFY(yellow.red() > 200 && yellow.green() > 180 && yellow.blue() < 100);
        // Rotation circles: yz red, xz green, xy blue, xw yellow, zw cyan, yw magenta.
        QCOMPARE(ui::channelColor(Channel::Ryz), red);
        QCOMPARE(ui::channelColor(Channel::Rxz), green);
        QCOMPARE(ui::channelColor(Channel::Rxy), blue);
        QCOMPARE(ui::channelColor(Channel::Rxw), yellow);
        const QColor cyan = ui::channelColor(Channel::Rzw),
                     magenta = ui::channelColor(Channel::Ryw);
        QVERIFY(cyan.green() > 180 && cyan.blue() > 180 && cyan.red() < 120);
        QVERIFY(magenta.red() > 180 && magenta.blue() > 180 && magenta.green() < 120);
        // Scale follows translate.
        for (int i = 0; i < 4; ++i)
            QCOMPARE(ui::channelColor(doc::channelAt(doc::channelIndex(Channel::Sx) + i)),
                     ui::channelColor(doc::channelAt(doc::channelIndex(Channel::Tx) + i)));
    }
};

QTEST_GUILESS_MAIN(ChannelStyleTest)
#include "test_ui_channel_style.moc"
