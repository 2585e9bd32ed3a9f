# reflex-nav in controller_server's place in a Nav2 stack (docs/nav2.md, "The recipe"):
# - reflex_nav, managed (lifecycle_manager_navigation configures, activates and bonds with
#   it: put `reflex_nav` where `controller_server` was in its node_names), its cmd_vel
#   remapped to cmd_vel_nav (into velocity_smoother, then collision_monitor, as
#   nav2_bringup's navigation_launch.py does), its costmap input to local_costmap/costmap;
# - the local costmap controller_server hosted: nav2_costmap_2d's standalone node, named
#   local_costmap in namespace local_costmap as controller_server names it (topics
#   local_costmap/costmap, costmap_raw, published_footprint; its clear services remapped
#   to controller_server's names, local_costmap/clear_entirely_local_costmap, ...);
# - lifecycle_manager_local_costmap for it, with bonds off (nav2_costmap_2d's node never
#   creates a bond, so it cannot be in a manager that has them).
# Include it beside (not inside) navigation_launch.py's namespaced group, with the same
# namespace, use_sim_time, autostart, params_file and log_level.

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, GroupAction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node, PushROSNamespace, SetParameter
from launch_ros.descriptions import ParameterFile
from nav2_common.launch import RewrittenYaml


def generate_launch_description():
    share = get_package_share_directory('reflex_nav')
    namespace = LaunchConfiguration('namespace')
    use_sim_time = LaunchConfiguration('use_sim_time')
    autostart = LaunchConfiguration('autostart')
    params_file = LaunchConfiguration('params_file')
    use_respawn = LaunchConfiguration('use_respawn')
    log_level = LaunchConfiguration('log_level')

    # As navigation_launch.py: absolute TF topics become the namespace's.
    remappings = [('/tf', 'tf'), ('/tf_static', 'tf_static')]

    # As navigation_launch.py: the namespace as the params file's root key.
    configured_params = ParameterFile(
        RewrittenYaml(
            source_file=params_file,
            root_key=namespace,
            param_rewrites={'autostart': autostart},
            convert_types=True,
        ),
        allow_substs=True,
    )

    # nav2_costmap_2d's own node is named `costmap` inside, so it serves
    # clear_entirely_costmap, ...; controller_server's costmap serves them as
    # clear_entirely_local_costmap, ..., the names the behaviour trees call.
    costmap_services = [
        ('clear_entirely_costmap', 'clear_entirely_local_costmap'),
        ('clear_except_costmap', 'clear_except_local_costmap'),
        ('clear_around_costmap', 'clear_around_local_costmap'),
        ('clear_around_pose_costmap', 'clear_around_pose_local_costmap'),
        ('get_cost_costmap', 'get_cost_local_costmap'),
    ]

    return LaunchDescription([
        DeclareLaunchArgument(
            'namespace', default_value='', description='Top-level namespace'),
        DeclareLaunchArgument(
            'use_sim_time', default_value='false',
            description='Use simulation (Gazebo) clock if true'),
        DeclareLaunchArgument(
            'autostart', default_value='true',
            description='Bring the local costmap up at once'),
        DeclareLaunchArgument(
            'params_file',
            default_value=os.path.join(share, 'config', 'nav2', 'nav2_params.yaml'),
            description='Nav2 parameters file with reflex_nav and local_costmap sections'),
        DeclareLaunchArgument(
            'use_respawn', default_value='False',
            description='Respawn a node that exits'),
        DeclareLaunchArgument(
            'log_level', default_value='info', description='log level'),
        GroupAction([
            SetParameter('use_sim_time', use_sim_time),
            PushROSNamespace(namespace=namespace),
            Node(
                package='reflex_nav',
                executable='reflex_nav',
                name='reflex_nav',
                output='screen',
                respawn=use_respawn,
                respawn_delay=2.0,
                parameters=[configured_params, {'managed': True}],
                arguments=['--ros-args', '--log-level', log_level],
                remappings=remappings + [
                    ('cmd_vel', 'cmd_vel_nav'),
                    ('costmap', 'local_costmap/costmap'),
                ],
            ),
            Node(
                package='nav2_costmap_2d',
                executable='nav2_costmap_2d',
                name='local_costmap',
                namespace='local_costmap',
                output='screen',
                respawn=use_respawn,
                respawn_delay=2.0,
                parameters=[configured_params],
                arguments=['--ros-args', '--log-level', log_level],
                remappings=remappings + costmap_services,
            ),
            Node(
                package='nav2_lifecycle_manager',
                executable='lifecycle_manager',
                name='lifecycle_manager_local_costmap',
                output='screen',
                arguments=['--ros-args', '--log-level', log_level],
                parameters=[
                    configured_params,
                    {'autostart': autostart,
                     'node_names': ['local_costmap/local_costmap'],
                     'bond_timeout': 0.0},
                ],
            ),
        ]),
    ])
