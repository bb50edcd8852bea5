#include "number_field_keys.h"

#include <QEvent>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>

namespace fourveo::ui {

namespace {

/// A key that could begin a number the user types: digits, a sign, a decimal point or comma.
bool startsANumber(const QKeyEvent &key) {
    const QString text = key.text();
    if (text.isEmpty())
        return false;
    const QChar c = text.front();
    return c.isDigit() || c == u'-' || c == u'+' || c == u'.' || c == u',';
}

/// What a field that is not being edited passes on to the window's shortcuts: characters that
/// cannot begin a number (letters, space), and undo and redo, since the field has no typing of
/// its own to undo. Delete, Backspace, arrows and the rest stay the field's.
bool isForTheWindow(const QKeyEvent &key) {
    if (key.matches(QKeySequence::Undo) || key.matches(QKeySequence::Redo))
        return true;
    const Qt::KeyboardModifiers modifiers =
        key.modifiers() & ~(Qt::ShiftModifier | Qt::KeypadModifier);
    if (modifiers != Qt::NoModifier || key.text().isEmpty() || !key.text().front().isPrint())
        return false;
    return !startsANumber(key);
}

class NumberFieldKeys : public QObject {
public:
    NumberFieldKeys(QWidget *field, QLineEdit *edit, std::function<void()> revert)
        : QObject(field)
        , m_field(field)
        , m_edit(edit)
        , m_revert(std::move(revert)) {}

protected:
    bool eventFilter(QObject *watched, QEvent *event) override {
        if (watched != m_field ||
            (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress))
            return QObject::eventFilter(watched, event);
        const auto *key = static_cast<QKeyEvent *>(event);
        const bool press = event->type() == QEvent::KeyPress;
        if (key->key() == Qt::Key_Escape && key->modifiers() == Qt::NoModifier && m_revert) {
            if (press) {
                m_edit->setModified(false); // first: the revert shows the value only then
                m_revert();
            } else {
                event->accept(); // Esc is the field's, not a window shortcut's
            }
            return true;
        }
        if (press || m_edit->isModified() || !isForTheWindow(*key))
            return QObject::eventFilter(watched, event);
        // Not accepted, the override lets the shortcut map have the key: a shortcut's letter
        // triggers it and never reaches the field. A key no shortcut wants comes back as a key
        // press and is typed as usual (and refused as a value if it is not one).
        event->ignore();
        return true;
    }

private:
    QWidget *m_field;
    QLineEdit *m_edit;
    std::function<void()> m_revert;
};

} // namespace

void installNumberFieldKeys(QWidget *field, QLineEdit *edit, std::function<void()> revert) {
    field->installEventFilter(new NumberFieldKeys(field, edit, std::move(revert)));
}

} // namespace fourveo::ui
