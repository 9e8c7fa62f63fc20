/** Copy `text`; `status` then says `copied`, or shows `refused` (by default the text itself, to copy by hand) when the browser will not. */
export async function copyText(text: string, status: Element, copied: string, refused = text): Promise<void> {
  try {
    await navigator.clipboard.writeText(text);
    status.textContent = copied;
  } catch {
    status.textContent = refused;
  }
}
