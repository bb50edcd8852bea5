#pragma once
// What the studio's window tests share: finding menu entries as a user reads them, and answering
// the modal dialogs a step brings up.
#include <QString>

#include <functional>
#include <memory>

class QAction;
class QMainWindow;
class QTimer;
class QWidget;

namespace fourveo::studio::test {

/// `text` without '&' and "...".
QString plain(QString text);

/// The menu bar's action `menu` > `item` (texts without '&' and "..."); an item whose text
/// only starts with `item` ("Undo Add hypercube") when none is equal.
QAction *menuAction(QMainWindow &window, const QString &menu, const QString &item);

/// Answers the next modal dialog with `answer` once it is up (the way a user clicks it), for as
/// long as the returned timer lives. It never lets a test hang: when no dialog comes up within
/// `deadlineMs`, or the answered one is still open then (a check in `answer` failed before it
/// closed the dialog), the test fails and the dialog is closed.
[[nodiscard]] std::unique_ptr<QTimer> whenModal(std::function<void(QWidget *)> answer,
                                                int deadlineMs = 30000);

} // namespace fourveo::studio::test
