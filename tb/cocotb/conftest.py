# SPDX-License-Identifier: Apache-2.0
"""pytest on tb/cocotb collects the runners only: test_polardot_axis.py and
test_polardot_shader.py are the cocotb modules that test_runner.py and
test_shader_runner.py run inside the simulator."""
collect_ignore = ["test_polardot_axis.py", "test_polardot_shader.py"]
