/** How the render layer edits the document: previews while a handle moves, one commit when it is let go. */
export interface Editor {
  /** Apply a patch of the document; returns the problems (empty when applied). */
  edit(patch: Record<string, unknown>, preview: boolean): string[];
  commit(): void;
}
