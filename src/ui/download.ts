/** Files the page hands to the browser to save: a PNG of the views, a class's answers (CSV). Loaded when one is saved. */
import { h } from './dom';

/** Save `blob` as a file named `fileName` (the browser's own download). */
export function downloadBlob(blob: Blob, fileName: string): void {
  const a = h('a', { href: URL.createObjectURL(blob), download: fileName });
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}

/** Save a picture as a PNG file named `fileName`. */
export function savePng(canvas: HTMLCanvasElement, fileName: string): Promise<void> {
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => {
      if (!blob) return reject(new Error('the browser made no PNG'));
      downloadBlob(blob, fileName);
      resolve();
    }, 'image/png'),
  );
}
