// The recording's progress: a modal dialog with a progress bar, the frame count and Cancel
// (Escape cancels too). Plain DOM; text only through textContent.

import "./record.css";

export class RecordDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly bar: HTMLProgressElement;
  private readonly status: HTMLParagraphElement;
  private readonly returnFocus: Element | null;
  private closing = false;

  constructor(title: string, onCancel: () => void) {
    this.returnFocus = document.activeElement;
    const dialog = document.createElement("dialog");
    dialog.className = "record-dialog";
    dialog.setAttribute("aria-labelledby", "record-title");
    dialog.setAttribute("aria-describedby", "record-status");
    const heading = document.createElement("h2");
    heading.id = "record-title";
    heading.textContent = title;
    const bar = document.createElement("progress");
    bar.className = "record-progress";
    bar.setAttribute("aria-labelledby", "record-title");
    bar.max = 1;
    bar.value = 0;
    const status = document.createElement("p");
    status.id = "record-status";
    status.className = "record-status";
    status.textContent = "Preparing…";
    const cancel = document.createElement("button");
    cancel.type = "button";
    cancel.className = "record-cancel";
    cancel.textContent = "Cancel";
    cancel.addEventListener("click", onCancel);
    // Escape, whichever way the browser delivers it: the key itself (the app's own key handler
    // may already have prevented its default), or the dialog's cancel and close events.
    dialog.addEventListener("keydown", (event) => {
      if (event.key === "Escape") {
        event.preventDefault();
        onCancel();
      }
    });
    dialog.addEventListener("cancel", (event) => {
      event.preventDefault();
      onCancel();
    });
    dialog.addEventListener("close", () => {
      if (!this.closing) onCancel();
    });
    dialog.append(heading, bar, status, cancel);
    document.body.append(dialog);
    dialog.showModal();
    cancel.focus();
    this.dialog = dialog;
    this.bar = bar;
    this.status = status;
  }

  progress(done: number, total: number): void {
    this.bar.max = Math.max(1, total);
    this.bar.value = done;
    this.status.textContent = `Frame ${done} of ${total}`;
  }

  say(text: string): void {
    this.status.textContent = text;
  }

  close(): void {
    this.closing = true;
    this.dialog.close();
    this.dialog.remove();
    if (this.returnFocus instanceof HTMLElement && this.returnFocus.isConnected) this.returnFocus.focus();
  }
}
