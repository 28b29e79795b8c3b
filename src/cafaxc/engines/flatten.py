"""Source-level inlining of ``register_jitable`` callees into a compiled entry before numba sees it.

numba compiles every ``register_jitable`` callee as a function of its own: its own pass pipeline, type inference,
LLVM library (optimised and machine-coded, then linked into its caller and optimised again) and call lowering; a
cold first call compiled ~50 such functions. `flatten` returns a function whose calls to registered functions are
replaced by the callees' bodies (locals renamed, arguments bound), so numba compiles a few larger functions. The
equations stay written once: the transform reads their source (`inspect`) as it is.

Only the compiled code changes, not its arithmetic: an inlined function's statements run in the same order on the
same values (its arguments are evaluated once, in the call's order, before its body; its result replaces the call),
so results are bitwise those of the calls. A callee is inlined when every ``return`` is in a tail position (an
``if`` that returns gets the rest of the body in both branches). A callee with a ``return`` inside a loop or with
both ``return x`` and a bare ``return``, a recursive call, a call in a place evaluated conditionally or repeatedly
(a branch of ``a if c else b`` that is not a whole assignment, ``and``/``or``, a ``while`` condition, a
comprehension, a ``prange`` loop body), a call in an assignment target or in the value of an augmented subscript
(``a[i] += v`` loads ``a[i]`` before ``v``) and a callee in ``keep`` stay calls, to a flattened copy of the callee:
numba then compiles it once for all its call sites (a large function called from several places, such as a model's
right-hand side, is cheaper to compile once). A function whose source file no longer compiles to the code it runs
(edited since its import) is not flattened: numba compiles its bytecode.
"""
import ast
import builtins
import linecache
import itertools
import re
import types

import numpy as np

from .. import ops
from ..ops import is_registered

# calls compiled as builtins of `cafaxc.ops` doing the same operations in place (numba compiles its overloads of
# these as functions of their own): the function called -> (builtin, number of positional arguments it takes)
_SUBSTITUTES = {id(builtins.min): (ops.min2, 2), id(builtins.max): (ops.max2, 2), id(np.empty): (ops.empty, 1)}
_SUFFIX = re.compile(r"__\d+$")  # inlined locals are name__k; the entry's own names never look like that


class NotInlinable(Exception):
    """A function that cannot be inlined at source level (its calls stay calls)."""


_DEFS = {}  # file name -> ({first line: FunctionDef} of every def in it, {(first line, name): code compiled from it})


def _function_def(fn):
    """The ``ast.FunctionDef`` of ``fn`` in its parsed file (shared: never modify it).

    Found by its first line (``co_firstlineno``: the first decorator's line or the def's), and only if the file's
    text compiles to the very code ``fn`` runs: a file edited since it was imported would otherwise be compiled as
    it is now (and cached under the key of the sources as they were imported).
    """
    filename = fn.__code__.co_filename
    if filename not in _DEFS:
        lines = linecache.getlines(filename)
        try:
            tree = ast.parse("".join(lines)) if lines else None
            module = compile(tree, filename, "exec", dont_inherit=True) if tree else None
        except (SyntaxError, ValueError):
            tree = None
        _DEFS[filename] = ({min([n.lineno] + [d.lineno for d in n.decorator_list]): n for n in _defs(tree)},
                           {(c.co_firstlineno, c.co_name): c for c in _codes(module)}) if tree else ({}, {})
    defs, codes = _DEFS[filename]
    node = defs.get(fn.__code__.co_firstlineno)
    if node is None or node.name != fn.__code__.co_name:
        raise NotInlinable(f"no source for {fn!r}")
    if codes.get((fn.__code__.co_firstlineno, fn.__code__.co_name)) != fn.__code__:
        raise NotInlinable(f"the source file of {fn!r} changed since it was imported")
    return node


def _codes(code):
    """``code`` and every code object nested in it (functions, comprehensions, classes)."""
    yield code
    for const in code.co_consts:
        if isinstance(const, type(code)):
            yield from _codes(const)


def _defs(node):
    """Every def in the statements of ``node`` (nested ones included; expressions are not searched)."""
    for field in ("body", "orelse", "finalbody", "handlers"):
        for stmt in getattr(node, field, ()):
            if isinstance(stmt, ast.FunctionDef):
                yield stmt
            if isinstance(stmt, (ast.stmt, ast.excepthandler)):
                yield from _defs(stmt)


def _resolve(fn, name):
    """The value of the free name ``name`` inside ``fn`` (closure cell, module global or builtin)."""
    code = fn.__code__
    if name in code.co_freevars:
        return fn.__closure__[code.co_freevars.index(name)].cell_contents
    if name in fn.__globals__:
        return fn.__globals__[name]
    if hasattr(builtins, name):
        return getattr(builtins, name)
    raise NotInlinable(f"name {name!r} of {fn.__qualname__} is not defined")


_UNSUPPORTED = (ast.Global, ast.Nonlocal, ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef, ast.Yield,
                ast.YieldFrom, ast.Try, ast.With, ast.NamedExpr, ast.Delete)


def _local_names(node):
    """Parameters and names bound in the body of the function ``node`` (its locals)."""
    names = {a.arg for a in node.args.posonlyargs + node.args.args + node.args.kwonlyargs}
    for stmt in node.body:
        for sub in ast.walk(stmt):
            if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                names.add(sub.id)
    return names


def _has_return(stmts):
    """True if a statement of ``stmts`` is or contains a ``return`` (expressions hold none)."""
    for s in stmts:
        if isinstance(s, ast.Return):
            return True
        if any(_has_return(getattr(s, field, ())) for field in ("body", "orelse", "finalbody")):
            return True
    return False


def _tail_form(stmts):
    """``stmts`` with every ``return`` in a tail position: an ``if`` that returns on some path gets the statements
    after it appended to both branches (the same nodes: a form is copied when inlined). Raises NotInlinable for a
    return inside a loop."""
    out = []
    for i, s in enumerate(stmts):
        if isinstance(s, ast.Return):
            out.append(s)
            return out
        if _has_return([s]):
            if not isinstance(s, ast.If):
                raise NotInlinable("return inside a loop")
            rest = stmts[i + 1:]
            out.append(ast.copy_location(ast.If(test=s.test, body=_tail_form(s.body + rest),
                                                orelse=_tail_form(s.orelse + rest)), s))
            return out
        out.append(s)
    return out


def _falls_through(stmts):
    """True if some path through ``stmts`` (in tail form) ends without a return."""
    if not stmts or isinstance(stmts[-1], ast.Return):
        return not stmts
    last = stmts[-1]
    if isinstance(last, ast.If):
        return _falls_through(last.body) or _falls_through(last.orelse)
    return True


def _returns_to_assignments(stmts, result):
    """Tail returns of ``stmts`` (in tail form) replaced by assignments to ``result`` (new nodes, ``stmts`` kept)."""
    out = []
    for s in stmts:
        if isinstance(s, ast.Return):
            if s.value is not None:
                out.append(ast.copy_location(ast.Assign(targets=[ast.Name(id=result, ctx=ast.Store())],
                                                        value=s.value), s))
        elif isinstance(s, ast.If) and _has_return([s]):
            body = _returns_to_assignments(s.body, result) or [ast.copy_location(ast.Pass(), s)]
            out.append(ast.copy_location(ast.If(test=s.test, body=body,
                                                orelse=_returns_to_assignments(s.orelse, result)), s))
        else:
            out.append(s)
    return out


def _is_docstring(s):
    return isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant) and isinstance(s.value.value, str)


def _at(node, where):
    """``node`` and everything in it located at ``where`` (an inlined body reports its call site's line)."""
    for sub in ast.walk(node):
        if "lineno" in sub._attributes:
            ast.copy_location(sub, where)
    return node


class _Flat:
    """The flat function being built: its locals and its global namespace (flat name -> value)."""

    def __init__(self, local_names, keep):
        self.locals = set(local_names)
        self.keep = keep
        self.names = {}
        self.counter = itertools.count(1)
        self.inlining = []  # the functions whose bodies are being inlined (a recursive call stays a call)
        self.in_prange = False  # the statement being flattened is in a prange loop body
        self._inlines = {}

    def name_for(self, value, name):
        """A global name holding ``value``: ``name`` unless a local or another value has it."""
        for candidate in itertools.chain([name], (f"{name}_g{k}" for k in itertools.count(1))):
            if candidate in self.locals:
                continue
            if candidate not in self.names:
                self.names[candidate] = value
            if self.names[candidate] is value:
                return candidate

    def substitute(self, call):
        """The `_SUBSTITUTES` builtin for ``call`` (``min(a, b)``, ``max(a, b)``, ``np.empty(shape)``), else None.

        None in a prange loop body: numba's parfors recognise ``m = max(m, x[i])`` as a reduction, not ``max2``.
        """
        if self.in_prange:
            return None
        func = call.func
        if isinstance(func, ast.Name):
            called = self.names.get(func.id)
        elif isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) and func.value.id in self.names:
            called = getattr(self.names[func.value.id], func.attr, None)
        else:
            return None
        builtin, n_args = _SUBSTITUTES.get(id(called), (None, None))
        if builtin is None or len(call.args) != n_args or call.keywords \
                or any(isinstance(a, ast.Starred) for a in call.args):
            return None
        return builtin

    def callee(self, call):
        """The registered function ``call`` calls (by a global name), or None."""
        if isinstance(call.func, ast.Name) and call.func.id in self.names:
            fn = self.names[call.func.id]
            if is_registered(fn) and fn not in _FLAT_COPIES:
                return fn
        return None

    # ---- statements ----------------------------------------------------------------------------------------

    def block(self, stmts, in_prange=False):
        out = []
        for s in stmts:
            out.extend(self.statement(s, in_prange))
        return out

    def statement(self, s, in_prange):
        """``s`` flattened: the statements of the calls it inlines, then ``s`` itself."""
        pre = []
        hoist = None if in_prange else pre
        self.in_prange = in_prange  # for its expressions (evaluated here, before any block it holds)
        if isinstance(s, ast.If):
            s.test = self.expression(s.test, hoist)
            s.body, s.orelse = self.block(s.body, in_prange), self.block(s.orelse, in_prange)
        elif isinstance(s, ast.For):
            s.iter = self.expression(s.iter, hoist)
            s.body = self.block(s.body, in_prange or self._is_prange(s.iter))
            s.orelse = self.block(s.orelse, in_prange)
        elif isinstance(s, ast.While):
            s.test = self.expression(s.test, None)  # evaluated on every iteration
            s.body, s.orelse = self.block(s.body, in_prange), self.block(s.orelse, in_prange)
        elif (isinstance(s, ast.Assign) and isinstance(s.value, ast.IfExp) and hoist is not None
              and self._calls_inlinable(s.value)):
            # x = a if c else b  ->  if c: x = a  else: x = b  (a branch still evaluated only when taken)
            branch = ast.If(test=s.value.test, body=[ast.Assign(targets=s.targets, value=s.value.body)],
                            orelse=[ast.Assign(targets=[_instance(t, {}, {}, None, None) for t in s.targets],
                                               value=s.value.orelse)])
            return self.statement(_at(branch, s), in_prange)
        elif isinstance(s, (ast.Assign, ast.AugAssign, ast.AnnAssign)) and s.value is not None:
            # Python evaluates the value before the targets, but loads an augmented subscript or attribute target
            # (a[i] += v: a, i, a[i], then v) first: the targets' calls stay in place (to flat copies), and so do
            # the calls of an augmented non-name target's value (a body hoisted before the statement would run
            # before those loads: a[i] += f(a) with f writing a[i] added to the new a[i])
            loaded_first = isinstance(s, ast.AugAssign) and not isinstance(s.target, ast.Name)
            s.value = self.expression(s.value, None if loaded_first else hoist)
            if isinstance(s, ast.Assign):
                s.targets = [self.expression(t, None) for t in s.targets]
            else:
                s.target = self.expression(s.target, None)
        elif isinstance(s, ast.Expr):
            s.value = self.expression(s.value, hoist)
            if isinstance(s.value, (ast.Constant, ast.Name)):  # an inlined call whose result is unused
                return pre
        elif isinstance(s, (ast.Return, ast.Raise, ast.Assert)):
            for field in ("value", "exc", "cause", "test", "msg"):
                if getattr(s, field, None) is not None:
                    setattr(s, field, self.expression(getattr(s, field), hoist))
        return pre + [s]

    def _is_prange(self, node):
        if not isinstance(node, ast.Call):
            return False
        if isinstance(node.func, ast.Attribute):
            return node.func.attr == "prange"
        return isinstance(node.func, ast.Name) and getattr(self.names.get(node.func.id), "__name__", "") == "prange"

    def _calls_inlinable(self, node):
        return any(isinstance(sub, ast.Call) and self.callee(sub) is not None for sub in ast.walk(node))

    def inlines_in(self, node):
        """True if evaluating ``node`` may inline a call (a call of a registered function outside ``keep``).

        Memoised per node (the node is kept with its answer, so that its id is not reused while the memo lives)."""
        known = self._inlines.get(id(node))
        if known is not None:
            return known[1]
        answer = isinstance(node, ast.Call) and self.callee(node) not in (None, *self.keep)
        answer = any([self.inlines_in(child) for child in ast.iter_child_nodes(node)]) or answer
        self._inlines[id(node)] = (node, answer)
        return answer

    def temporary(self, value, pre):
        """A new local assigned ``value`` in ``pre``; its name."""
        name = f"value__{next(self.counter)}"
        self.locals.add(name)
        pre.append(_at(ast.Assign(targets=[ast.Name(id=name, ctx=ast.Store())], value=value), value))
        return _at(ast.Name(id=name, ctx=ast.Load()), value)

    # ---- expressions and calls -------------------------------------------------------------------------------

    def expression(self, node, pre):
        """``node`` with inlinable calls replaced by their results, their statements appended to ``pre`` in
        evaluation order (``pre`` None: nothing may be hoisted, calls go to flattened copies)."""
        return _Calls(self, pre).visit(node)

    def inline(self, call, fn, pre):
        """Append the body of ``fn`` bound to the (flat) arguments of ``call`` to ``pre``; return its result."""
        if fn in self.inlining:
            raise NotInlinable(f"{fn.__qualname__} calls itself")  # inlining it into itself would never end
        form = _inline_form(fn)
        if len(call.args) > len(form.params) or any(isinstance(a, ast.Starred) for a in call.args) \
                or any(k.arg is None for k in call.keywords):
            raise NotInlinable("unsupported call form")
        given = dict(zip(form.params, call.args))
        for k in call.keywords:
            if k.arg not in form.params or k.arg in given:
                raise NotInlinable("unsupported keyword argument")
            given[k.arg] = k.value
        k = next(self.counter)
        mapping = {name: f"{name}__{k}" for name in form.locals}
        self.locals.update(mapping.values())
        bound, setup = {}, []
        # the arguments in the call's order (positional, then keywords as written: f(q=a[0], p=g(a)) reads a[0]
        # before g runs), each evaluated once, then the defaults
        order = form.params[:len(call.args)] + [k.arg for k in call.keywords]
        for name in order + [name for name in form.params if name not in given]:
            if name in given:
                value = given[name]
            elif name in form.defaults:
                value = ast.Constant(form.defaults[name])
            else:
                raise NotInlinable(f"parameter {name!r} of {fn.__qualname__} has no argument")
            if name not in form.stored and isinstance(value, (ast.Constant, ast.Name)):
                bound[name] = value  # a name or a constant is used as it is
            else:
                setup.append(_at(ast.Assign(targets=[ast.Name(id=mapping[name], ctx=ast.Store())], value=value),
                                 call))
        free = {name: self.name_for(value, name) for name, value in form.free.items()}
        body = [_instance(s, mapping, bound, free, call) for s in form.body]
        pre.extend(setup)  # the arguments are flat already
        self.inlining.append(fn)
        try:
            pre.extend(self.block(body))
        finally:
            self.inlining.pop()
        if form.result is None:
            return _at(ast.Constant(None), call)
        return _instance(form.result, mapping, bound, free, call)


class _Form:
    """A function prepared for inlining: parameters, defaults, locals, free names (their values), body with its
    tail returns assigned to the local ``return`` and the result expression (None: no value)."""

    def __init__(self, fn):
        node = _function_def(fn)
        args = node.args
        if args.vararg or args.kwarg or args.kwonlyargs or args.posonlyargs:
            raise NotInlinable("only plain positional parameters are inlined")
        body = [s for s in node.body if not _is_docstring(s)]
        nodes = [sub for s in body for sub in ast.walk(s)]  # one walk for every question below
        if any(isinstance(sub, _UNSUPPORTED) for sub in nodes):
            raise NotInlinable("unsupported construct")
        returns = [sub for sub in nodes if isinstance(sub, ast.Return)]
        returns_value = any(sub.value is not None for sub in returns)
        if returns_value and any(sub.value is None for sub in returns):
            # return x on one path, a bare return (None) on another: the result would be unassigned there
            raise NotInlinable(f"{fn.__qualname__} returns a value on some paths and None on others")
        names = [sub for sub in nodes if isinstance(sub, ast.Name)]
        self.params = [a.arg for a in args.args]
        self.stored = {sub.id for sub in names if isinstance(sub.ctx, ast.Store)}
        self.locals = set(self.params) | self.stored
        free = {sub.id for sub in names} - self.locals
        if returns:
            body = _tail_form(body)
        if returns_value and _falls_through(body):
            raise NotInlinable(f"{fn.__qualname__} returns a value on some paths only")
        self.defaults = {name: value for name, value in
                         zip(self.params[len(self.params) - len(fn.__defaults__ or ()):], fn.__defaults__ or ())
                         if type(value) in (int, float, bool)}
        if len(returns) == 1 and body and body[-1] is returns[0] and isinstance(returns[0].value, (ast.Name,
                                                                                                   ast.Constant)):
            self.result = body.pop().value  # return x: the result is x itself
        elif returns_value:
            self.locals.add("return")
            body = _returns_to_assignments(body, "return")
            self.result = ast.Name(id="return", ctx=ast.Load())
        else:
            body = _returns_to_assignments(body, "")
            self.result = None
        self.body = body
        self.free = {name: _resolve(fn, name) for name in sorted(free)}


_FORMS = {}


def _inline_form(fn):
    if fn not in _FORMS:
        try:
            _FORMS[fn] = _Form(fn)
        except NotInlinable as error:
            _FORMS[fn] = error
    form = _FORMS[fn]
    if isinstance(form, NotInlinable):
        raise form
    return form


def _instance(node, mapping, bound, free, where):
    """A copy of ``node`` with names renamed (locals by ``mapping``, free names by ``free`` (None: kept), bound
    parameters replaced by copies of their arguments) and every location set to ``where`` (None: kept)."""
    if isinstance(node, list):
        return [_instance(v, mapping, bound, free, where) for v in node]
    if isinstance(node, ast.Name):
        if node.id in bound:
            return _instance(bound[node.id], {}, {}, None, None)
        name = mapping.get(node.id) or (free[node.id] if free is not None else node.id)
        new = ast.Name(id=name, ctx=node.ctx)
    elif isinstance(node, ast.AST):
        new = type(node)(*[_instance(getattr(node, field, None), mapping, bound, free, where)
                           for field in node._fields])
    else:
        return node
    source = where if where is not None else node
    if "lineno" in node._attributes and hasattr(source, "lineno"):
        ast.copy_location(new, source)
    return new


def _trivial(node):
    """A name, a constant or an attribute of a name: its value cannot change while an inlined body runs (an inlined
    body assigns only its own, renamed locals; arrays are not resized)."""
    return isinstance(node, (ast.Name, ast.Constant)) or (isinstance(node, ast.Attribute)
                                                            and isinstance(node.value, ast.Name))


class _Calls:
    """Inlines the calls of an expression in evaluation order, appending their statements to ``pre``.

    A sub-expression evaluated before an inlined call (an earlier operand or argument) is first stored in a
    temporary (unless `_trivial`), so that it keeps the value it had before the call's body ran. Parts evaluated
    conditionally or repeatedly (``pre`` None, the branches of ``a if c else b``, ``and``/``or`` operands after the
    first, comprehensions) keep their calls, to flattened copies.
    """

    def __init__(self, flat, pre):
        self.flat, self.pre = flat, pre

    def visit(self, node):
        if isinstance(node, ast.IfExp):
            node.test = self.visit(node.test)
            node.body, node.orelse = self._kept(node.body), self._kept(node.orelse)
            return node
        if isinstance(node, ast.BoolOp):
            node.values = [self.visit(node.values[0])] + [self._kept(v) for v in node.values[1:]]
            return node
        if isinstance(node, (ast.ListComp, ast.SetComp, ast.DictComp, ast.GeneratorExp)):
            return self._children(node, _Calls(self.flat, None))
        if isinstance(node, ast.Lambda):
            raise NotInlinable("lambda")
        node = self._children(node, self)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and isinstance(node.right, ast.Constant) \
                and type(node.right.value) is int and not self.flat.in_prange:
            # x ** 2: numba compiles its float-to-int power as a loop of its own; the builtin unrolls it (not in a
            # prange body, where numba's parfor analysis sees the operators themselves)
            return ast.copy_location(ast.Call(func=ast.Name(id=self.flat.name_for(ops.ipow, "ipow"), ctx=ast.Load()),
                                              args=[node.left, node.right], keywords=[]), node)
        return self._call(node) if isinstance(node, ast.Call) else node

    def _kept(self, node):
        return _Calls(self.flat, None).visit(node)

    def _children(self, node, visitor):
        """``node`` with its child expressions visited in evaluation order (its fields' order)."""
        slots = []  # (field, index or None) of each child expression, in order
        for field in node._fields:
            value = getattr(node, field, None)
            if isinstance(value, ast.expr):
                slots.append((field, None))
            elif isinstance(value, list):
                slots.extend((field, i) for i, v in enumerate(value) if isinstance(v, ast.expr))
        later = [visitor.pre is not None and self.flat.inlines_in(_get(node, slot)) for slot in slots]
        for n, slot in enumerate(slots):
            child = visitor.visit(_get(node, slot))
            if any(later[n + 1:]) and not _trivial(child):
                child = self.flat.temporary(child, visitor.pre)  # its value before a later call's body runs
            _set(node, slot, child)
        return node

    def _call(self, node):
        builtin = self.flat.substitute(node)
        if builtin is not None:
            node.func = ast.copy_location(ast.Name(id=self.flat.name_for(builtin, builtin.__name__), ctx=ast.Load()),
                                          node.func)
            return node
        fn = self.flat.callee(node)
        if fn is None:
            return node
        if self.pre is not None and fn not in self.flat.keep:
            try:
                return self.flat.inline(node, fn, self.pre)
            except NotInlinable:
                pass
        copy_ = flat_copy(fn, self.flat.keep)
        node.func = ast.copy_location(ast.Name(id=self.flat.name_for(copy_, copy_.__name__), ctx=ast.Load()),
                                      node.func)
        return node


def _get(node, slot):
    field, index = slot
    return getattr(node, field) if index is None else getattr(node, field)[index]


def _set(node, slot, value):
    field, index = slot
    if index is None:
        setattr(node, field, value)
    else:
        getattr(node, field)[index] = value


_COPIES = {}
_FLAT_COPIES = set()  # the callees of calls that are not inlined: never inlined themselves


def flat_copy(fn, keep=()):
    """A registered stand-in for ``fn`` whose compiled code is `flatten` (fn, keep), memoised: the callee of a call
    that is not inlined.

    The stand-in runs ``fn``'s own code in Python; numba asks for its implementation (and so flattens ``fn``) only
    when it types a call to it, i.e. when it compiles: an entry loaded from numba's cache never flattens it.
    """
    key = (fn, tuple(keep))
    if key not in _COPIES:
        stand_in = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
        stand_in.__qualname__, stand_in.__doc__, stand_in.__module__ = fn.__qualname__, fn.__doc__, fn.__module__
        flat = []

        def implementation(*args):
            if not flat:
                flat.append(flatten(fn, keep))
            return flat[0]

        ops.register_implementation(stand_in, implementation)
        _FLAT_COPIES.add(stand_in)
        _COPIES[key] = stand_in
    return _COPIES[key]


def flatten(fn, keep=()):
    """``fn`` with its calls to registered functions inlined at source level (see the module docstring).

    Parameters
    ----------
    fn : function
        A plain Python function (a closure or a function with its own globals included).
    keep : sequence of functions
        Registered functions that stay calls (to their flattened copies).

    Returns
    -------
    function
        A new function of the same name, signature, file and first line (numba's cache locates an entry by its file
        and keys it on its bytecode), or ``fn`` itself if it cannot be flattened (no source, unsupported
        constructs); `flat_source` shows its code.
    """
    try:
        source = _function_def(fn)
        own = _local_names(source)
        if any(_SUFFIX.search(name) for name in own):
            return fn
        flat = _Flat(own, keep)
        free = {sub.id: flat.name_for(_resolve(fn, sub.id), sub.id) for s in source.body for sub in ast.walk(s)
                if isinstance(sub, ast.Name) and sub.id not in own}
        node = ast.copy_location(ast.FunctionDef(name="__flat__", args=_bare_arguments(source.args), body=[],
                                                 decorator_list=[], returns=None, type_comment=None), source)
        node.body = flat.block(_instance(source.body, {name: name for name in own}, {}, free, None))
    except NotInlinable:
        return fn
    # defined under a name no global has (__flat__), then named as fn
    module = ast.fix_missing_locations(ast.Module(body=[node], type_ignores=[]))
    namespace = dict(flat.names)
    exec(compile(module, fn.__code__.co_filename, "exec"), namespace)
    new = namespace.pop("__flat__")
    new.__name__, new.__qualname__, new.__doc__, new.__module__ = fn.__name__, fn.__qualname__, fn.__doc__, \
        fn.__module__
    new.__defaults__, new.__kwdefaults__ = fn.__defaults__, fn.__kwdefaults__
    new.__flat_module__ = module
    return new


def _bare_arguments(args):
    """``args`` without defaults and annotations: their expressions name values of ``fn``'s module, which the flat
    function's namespace need not hold (its defaults are ``fn``'s own, set after)."""
    def bare(a):
        return None if a is None else ast.arg(arg=a.arg)

    return ast.arguments(posonlyargs=[bare(a) for a in args.posonlyargs], args=[bare(a) for a in args.args],
                         vararg=bare(args.vararg), kwonlyargs=[bare(a) for a in args.kwonlyargs],
                         kw_defaults=[None] * len(args.kwonlyargs), kwarg=bare(args.kwarg), defaults=[])


def flat_source(fn):
    """The source numba compiles for a function made by `flatten` (for reading and tests)."""
    return ast.unparse(fn.__flat_module__)
