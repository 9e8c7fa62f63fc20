/**
 * The join page (`/join/`, join/index.html): a student types the class's
 * code and goes to the app in that class (`../#class=<id>`). The theme is
 * the link's (`?theme=dark`), as the app's is.
 */
import './join.css';
import { codeField } from './joinByCode';

const theme = new URLSearchParams(location.search).get('theme');
if (theme === 'dark' || theme === 'projector') document.documentElement.dataset.theme = theme;
const field = codeField((id) => location.assign(new URL(`../#class=${id}`, location.href).href), 'join');
document.getElementById('join')!.replaceWith(field);
field.querySelector('input')!.focus();
