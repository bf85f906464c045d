// A native <dialog> opened as a modal by a button: closed by its × button ([data-close]), by Escape (the browser's
// own cancel) or by a click on the backdrop; focus goes back to the button that opened it. While one is open the
// page's shortcuts stay off (main.js), so keys typed in it never drive the page behind it.

export class Modal {
  /** onOpen(): fills the dialog just before it shows (with the values of the scenario as it is then). */
  constructor(dialog, opener, onOpen = () => {}) {
    this.dialog = dialog;
    this.opener = opener;
    this.onOpen = onOpen;
    opener.addEventListener('click', () => this.open());
    dialog.querySelector('[data-close]').addEventListener('click', () => this.close());
    // the dialog box has no padding of its own (its content has), so a click on the dialog itself is on the backdrop
    dialog.addEventListener('click', (e) => { if (e.target === dialog) this.close(); });
    dialog.addEventListener('close', () => this.opener.focus());
  }

  get isOpen() { return this.dialog.open; }

  open() {
    if (this.dialog.open) return;
    this.onOpen();
    this.dialog.showModal();
    this.dialog.querySelector('.dialog-body').scrollTop = 0;
  }

  close() { if (this.dialog.open) this.dialog.close(); }
}

/** Is a modal dialog open on the page? */
export const modalOpen = () => !!document.querySelector('dialog[open]');
