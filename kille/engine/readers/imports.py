"""Imports between domain files: resolving them, detecting cycles, merging what they declare.

An import is relative to the importing file. The parts of a domain are merged in the order they
are read: models are appended, a variable or parameter declared again replaces the earlier
declaration, and the importing file's own settings win over the settings it imports.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from kille.engine.domain import Domain, Model, VariableSpec
from kille.engine.readers.validation import Where


def resolve_import(importing: Path, href: str, chain: tuple[Path, ...], where: Where) -> Path:
    """The file an import names, checked to exist and not to close a cycle.

    Args:
        importing: The file that declares the import.
        href: The imported file, relative to the importing file.
        chain: The files being read, outermost first (the importing file last).
        where: The place of the import declaration.

    Raises:
        DomainError: when the file does not exist or is already being read.
    """
    target = (importing.parent / href).resolve()
    if not target.is_file():
        raise where.error(f"imported file '{href}' not found (looked for {target})")
    if target in chain:
        cycle = " -> ".join(p.name for p in (*chain[chain.index(target) :], target))
        raise where.error(f"import cycle: {cycle}")
    return target


@dataclass
class DomainParts:
    """What a domain file declares, gathered while reading it (imports merged in order)."""

    own_settings: dict[str, object] = field(default_factory=dict)
    imported_settings: dict[str, object] = field(default_factory=dict)
    initial_state: dict[str, VariableSpec] = field(default_factory=dict)
    parameters: dict[str, VariableSpec] = field(default_factory=dict)
    models: list[Model] = field(default_factory=list)
    imports: list[str] = field(default_factory=list)

    def add_variable(self, spec: VariableSpec) -> None:
        """Declare an initial-state variable (replacing an earlier declaration)."""
        self.initial_state.pop(spec.name, None)
        self.initial_state[spec.name] = spec

    def add_parameter(self, spec: VariableSpec) -> None:
        """Declare a parameter (replacing an earlier declaration)."""
        self.parameters.pop(spec.name, None)
        self.parameters[spec.name] = spec

    def add_import(self, path: Path, imported: Domain) -> None:
        """Merge an imported domain at this point of the file."""
        self.imports.append(str(path))
        self.imports.extend(i for i in imported.imports if i not in self.imports)
        self.imported_settings.update(imported.settings)
        for spec in imported.initial_state:
            self.add_variable(spec)
        for spec in imported.parameters:
            self.add_parameter(spec)
        self.models.extend(imported.models)

    def build(self, name: str, path: Path) -> Domain:
        """The finished domain."""
        settings = {**self.imported_settings, **self.own_settings}
        return Domain(
            name=name,
            path=str(path),
            settings=MappingProxyType(settings),
            initial_state=tuple(self.initial_state.values()),
            parameters=tuple(self.parameters.values()),
            models=tuple(self.models),
            imports=tuple(self.imports),
        )
