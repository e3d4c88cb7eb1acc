# The bench front's Python package (catkin_python_setup).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["retrieval_bench"], package_dir={"": "python"}))
