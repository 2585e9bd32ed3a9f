# reflex-nav's node alone: `ros2 launch reflex_nav reflex_nav.launch.py`.
# Arguments: params_file (default: the package's config/reflex_nav.yaml), use_sim_time,
# managed (false: the node drives from its start; true: it waits Unconfigured for a
# lifecycle manager), namespace, log_level. docs/nav2.md, "Launch files".

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    share = get_package_share_directory('reflex_nav')
    namespace = LaunchConfiguration('namespace')
    params_file = LaunchConfiguration('params_file')
    use_sim_time = LaunchConfiguration('use_sim_time')
    managed = LaunchConfiguration('managed')
    log_level = LaunchConfiguration('log_level')

    # As nav2_bringup: absolute /tf and /tf_static become the namespace's.
    remappings = [('/tf', 'tf'), ('/tf_static', 'tf_static')]

    return LaunchDescription([
        DeclareLaunchArgument(
            'namespace', default_value='', description='Namespace of the node'),
        DeclareLaunchArgument(
            'params_file',
            default_value=os.path.join(share, 'config', 'reflex_nav.yaml'),
            description='ROS 2 parameters file (a reflex_nav: ros__parameters: section)'),
        DeclareLaunchArgument(
            'use_sim_time', default_value='false',
            description='Use the /clock topic (simulation) as the node\'s time'),
        DeclareLaunchArgument(
            'managed', default_value='false',
            description='Lifecycle node: start Unconfigured, driven by a lifecycle manager'),
        DeclareLaunchArgument(
            'log_level', default_value='info', description='Log level'),
        Node(
            package='reflex_nav',
            executable='reflex_nav',
            name='reflex_nav',
            namespace=namespace,
            output='screen',
            parameters=[params_file, {'use_sim_time': use_sim_time, 'managed': managed}],
            arguments=['--ros-args', '--log-level', log_level],
            remappings=remappings,
        ),
    ])
