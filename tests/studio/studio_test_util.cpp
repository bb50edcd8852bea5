#include "studio_test_util.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTimer>
#include <QtTest>

namespace fourveo::studio::test {

QString plain(QString text) {
    return text.remove(QLatin1Char('&')).remove(QStringLiteral("..."));
}

/// The menu bar's action `menu` > `item` (texts without '&' and "..."); an item whose text
/// only starts with `item` ("Undo Add hypercube") when none is equal.
QAction *menuAction(QMainWindow &window, const QString &menu, const QString &item) {
    QAction *prefixed = nullptr;
    for (QAction *top : window.menuBar()->actions())
        if (plain(top->text()) == menu && top->menu())
            for (QAction *a : top->menu()->actions()) {
                if (plain(a->text()) == item)
                    return a;
                if (!prefixed && plain(a->text()).startsWith(item))
                    prefixed = a;
            }
    if (!prefixed)
        qWarning("no menu item %s > %s", qPrintable(menu), qPrintable(item));
    return prefixed;
}

/// Answers the next modal dialog with `answer` once it is up (the way a user clicks it), for as
/// long as the returned timer lives. It never lets a test hang: when no dialog comes up within
/// `deadlineMs`, or the answered one is still open then (a check in `answer` failed before it
/// closed the dialog), the test fails and the dialog is closed.
std::unique_ptr<QTimer> whenModal(std::function<void(QWidget *)> answer, int deadlineMs) {
    auto timer = std::make_unique<QTimer>();
    timer->setInterval(20);
    QTimer *poll = timer.get();
    auto answered = std::make_shared<bool>(false);
    QElapsedTimer clock;
    clock.start();
    QObject::connect(poll, &QTimer::timeout, [poll, answer, answered, clock, deadlineMs] {
        QWidget *modal = QApplication::activeModalWidget();
        if (!*answered && modal) {
            *answered = true;
            answer(modal);
            return;
        }
        if (*answered && !modal) {
            poll->stop(); // answered and closed
            return;
        }
        if (clock.elapsed() > deadlineMs) {
            poll->stop();
            if (modal)
                modal->close();
            QTest::qFail(*answered ? "the answered modal dialog was still open at the deadline"
                                   : "no modal dialog came up before the deadline",
                         __FILE__, __LINE__);
        }
    });
    poll->start();
    return timer;
}

} // namespace fourveo::studio::test
