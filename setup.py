# Used by catkin_python_setup() only (the package is built with colcon/catkin, not pip).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import find_packages, setup

setup(
    **generate_distutils_setup(
        packages=find_packages(where="python", include=["dynamic_gap", "dynamic_gap.*"]),
        package_dir={"": "python"},
        package_data={"dynamic_gap": ["**/*.yaml", "**/*.pgm", "**/*.png"]},
    )
)
