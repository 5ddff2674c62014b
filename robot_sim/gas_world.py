"""Loading a gas world file of config/worlds/: the closed-form plume or the filament plume (no ROS).

A world file's `model` says which: `closed_form` (robot_sim.plume: the steady advection-diffusion plume, the
leak estimator's model and a fast world for unit tests; the default when `model` is absent) or `filaments`
(robot_sim.filament_plume: a turbulent, intermittent plume). Both answer `concentration_ppm(x, y, z, t)` and
list their `sources`, which is all a simulated sensor needs. Files are read bounded
(footpad_robot.bounded_files); a document of the wrong shape is one InputFileError naming the file.
"""
from typing import Optional

from footpad_robot.bounded_files import load_yaml_mapping, schema_errors
from robot_sim.filament_plume import FilamentPlume, spec_from_dict
from robot_sim.plume import WORLD_FILE, sources_from_dict, world_from_dict as closed_form_from_dict

MODELS = ('closed_form', 'filaments')
GAS_WORLD_FILE = 'gas ' + WORLD_FILE  # either model
SHAPE = GAS_WORLD_FILE + ' (model, sources, ... as in config/worlds/gas_leak.yaml or gas_leak_filaments.yaml)'


def world_from_dict(doc, seed: Optional[int] = None):
    """The world a file describes; seed (filament worlds) overrides the file's `seed`."""
    model = doc.get('model', 'closed_form')
    if model == 'closed_form':
        return closed_form_from_dict(doc)
    if model == 'filaments':
        return FilamentPlume(spec_from_dict(doc, sources_from_dict(doc)), seed)
    raise ValueError(f'unknown world model {model!r} (known: {", ".join(MODELS)})')


def load_world_doc(path) -> dict:
    return load_yaml_mapping(path, GAS_WORLD_FILE)


def load_world(path, seed: Optional[int] = None):
    document = load_world_doc(path)
    with schema_errors(path, SHAPE):
        return world_from_dict(document, seed)


def read_sources(path):
    """The sources of a world file of either model (where the truth is, in simulation)."""
    document = load_world_doc(path)
    with schema_errors(path, SHAPE):
        return sources_from_dict(document)
