# Used by catkin_python_setup() only (the package is built with colcon/catkin, not pip).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["dynamic_gap"], package_dir={"": "python"}))
