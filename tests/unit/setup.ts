/** Before each test file: the document's schema loaded, as the page has it once anything from outside is set. */
import { loadDocumentSchema } from '../../src/state/document';

await loadDocumentSchema();
