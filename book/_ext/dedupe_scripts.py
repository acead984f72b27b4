"""Drop repeated inline scripts from every page.

sphinx-thebe adds its configuration script on every ``env-before-read-docs``
event, and a jupyter-book build fires that event twice, so every page declared
``const THEBE_JS_URL`` twice and the browser logged a SyntaxError.  Scripts are
kept in order; a script identical to an earlier one is dropped.
"""


def _key(script):
    # The priority is left out: the two copies are added at different priorities.
    # The two copies also differ in an empty versus a missing file name.
    return (getattr(script, "filename", None) or None, tuple(sorted(getattr(script, "attributes", {}).items())))


def _dedupe_context(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts:
        seen, kept = set(), []
        for script in scripts:
            if _key(script) not in seen:
                seen.add(_key(script))
                kept.append(script)
        context["script_files"] = kept


def setup(app):
    app.connect("html-page-context", _dedupe_context, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
