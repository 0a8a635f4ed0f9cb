<world>
    <window width="1024" height="512" />
    <camera>
        <position x="3" y="2" z="1" />
        <lookAt x="0.5" y="-1" z="0" />
        <up x="0" y="0" z="1" />
        <projection fov="45" near="0.5" far="250" />
    </camera>
</world>