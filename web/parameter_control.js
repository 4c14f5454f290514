// One core setting as a form control, set up from its parameter (lnslab.parameters()): a number
// input with the setting's bounds for integers and reals, a select of its choices, a text input
// for integer lists and text. Values travel as text, exactly as the command line writes them, so
// configure(), the URL hash and the native command carry the same strings and only the core
// parses them.

const NUMBER_TYPES = ['integer', 'real'];

/** Sets up `control` (an <input> or <select>) for `parameter` and shows its default. A select
 * lists `entries` ([{name, description}], a registry's) when given, else the parameter's choices;
 * each entry's description is its tooltip. */
export function setUpControl(control, parameter, entries) {
  control.title = parameter.description;
  if (control instanceof HTMLSelectElement) {
    const items = entries ?? parameter.choices.map((name) => ({ name, description: '' }));
    control.replaceChildren(...items.map(({ name, description, neural }) => {
      // A neural strategy needs the native lnslab's LibTorch: listed, not chosen, on the page.
      const option = new Option(neural ? `${name} (native only)` : name, name);
      option.disabled = Boolean(neural);
      if (description) option.title = description;
      return option;
    }));
  } else if (NUMBER_TYPES.includes(parameter.type)) {
    control.type = 'number';
    control.min = parameter.min;
    control.max = parameter.max;
    control.step = parameter.type === 'integer' ? '1' : 'any';
    // An optional setting left empty means "none", e.g. no time limit.
    if (parameter.optional) control.placeholder = 'none';
  } else {
    control.type = 'text';
    control.spellcheck = false;
  }
  writeControl(control, parameter, parameter.default);
}

/** A labelled control for `parameter` (an option of a strategy, replan or initial solver): a
 * <label> holding the option's name, the control (id `option-<name>`) and its description. A
 * text setting (a file's contents, such as a model) gets a file picker. */
export function makeLabelledControl(parameter) {
  const control = document.createElement(parameter.type === 'choice' ? 'select' : 'input');
  control.id = `option-${parameter.name}`;
  control.name = parameter.name;
  if (parameter.type === 'text') {
    control.type = 'file';
    control.accept = '.json';
    control.title = parameter.description;
  } else {
    setUpControl(control, parameter);
  }
  const hint = document.createElement('span');
  hint.className = 'hint';
  hint.textContent = parameter.description;
  const label = document.createElement('label');
  label.append(parameter.name, control, hint);
  return { label, control };
}

/** The value of `control` as the text the core parses ('none' for an empty optional number). */
export function readControl(control, parameter) {
  const text = control.value.trim();
  return text === '' && parameter.optional ? 'none' : text;
}

/** Shows `text` in `control`: 'none' of an optional number as an empty field; a select keeps its
 * value unless `text` is one of its choices. */
export function writeControl(control, parameter, text) {
  if (control instanceof HTMLSelectElement) {
    chooseListed(control, text);
  } else {
    control.value = text === 'none' && NUMBER_TYPES.includes(parameter.type) ? '' : text;
  }
}

/** Selects `text` in `select` when it is one of its options; otherwise leaves the choice as is. */
export function chooseListed(select, text) {
  if (Array.from(select.options, (o) => o.value).includes(text)) select.value = text;
}
