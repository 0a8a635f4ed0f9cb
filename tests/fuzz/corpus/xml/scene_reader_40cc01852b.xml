<world>
    <window width="640" />
    <camera>
        <position x="1" y="2" z="3" />
        <projection fov="30" />
    </camera>
</world>