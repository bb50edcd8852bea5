// The shortcut tables of the two keymap presets: the Maya keys of docs/architecture.md, Blender's
// own, no key used twice within a preset, and none of the keys the viewports keep for themselves.
#include <fourveo/ui/keymap_shortcuts.h>

#include <QSet>
#include <QtTest>

using namespace fourveo;
using ui::StudioAction;

class KeymapShortcutsTest : public QObject {
    Q_OBJECT

    static QKeySequence first(ui::KeymapChoice k, StudioAction a) {
        const auto keys = ui::shortcutsFor(k, a);
        return keys.isEmpty() ? QKeySequence() : keys.front();
    }

private slots:
    void mayaHasTheDesignKeys() {
        using K = ui::KeymapChoice;
        QCOMPARE(ui::shortcutsFor(K::Maya, StudioAction::Play),
                 QList<QKeySequence>({QKeySequence("Alt+V"), QKeySequence("Space")}));
        QCOMPARE(first(K::Maya, StudioAction::StepBack), QKeySequence("Alt+,"));
        QCOMPARE(first(K::Maya, StudioAction::StepForward), QKeySequence("Alt+."));
        QCOMPARE(first(K::Maya, StudioAction::SetKey), QKeySequence("S"));
        QCOMPARE(first(K::Maya, StudioAction::Hide), QKeySequence("H"));
    }
    void blenderHasBlendersKeys() {
        using K = ui::KeymapChoice;
        QCOMPARE(first(K::Blender, StudioAction::SelectAll), QKeySequence("A"));
        QCOMPARE(first(K::Blender, StudioAction::Duplicate), QKeySequence("Shift+D"));
        QCOMPARE(first(K::Blender, StudioAction::Delete), QKeySequence("X"));
        QCOMPARE(first(K::Blender, StudioAction::Play), QKeySequence("Space"));
        QCOMPARE(first(K::Blender, StudioAction::StepForward), QKeySequence("Right"));
        QCOMPARE(first(K::Blender, StudioAction::NextKey), QKeySequence("Up"));
    }
    void noKeyIsUsedTwiceOrTakenFromTheViewports() {
        // The viewports' own keys, the same in both presets; Maya's viewport also takes A and F,
        // Blender's the keypad period and Home.
        const QSet<QString> viewport = {"Q", "W", "E", "R", "[", "]", "I", "J", "K", "L", "U",
                                        "O", "G", "M", "P", "1", "2", "3", "4", "+", "-", "="};
        for (const auto keymap : {ui::KeymapChoice::Maya, ui::KeymapChoice::Blender}) {
            QSet<QString> seen;
            for (int i = 0; i < ui::kStudioActionCount; ++i)
                for (const QKeySequence &k : ui::shortcutsFor(keymap, StudioAction(i))) {
                    const QString text = k.toString(QKeySequence::PortableText);
                    QVERIFY2(!seen.contains(text), qPrintable(text));
                    seen.insert(text);
                    QVERIFY2(!viewport.contains(text), qPrintable(text));
                    if (keymap == ui::KeymapChoice::Maya)
                        QVERIFY(text != "A" && text != "F");
                    else
                        QVERIFY(text != "Home");
                }
        }
    }
};

QTEST_GUILESS_MAIN(KeymapShortcutsTest)
#include "test_ui_keymap_shortcuts.moc"
