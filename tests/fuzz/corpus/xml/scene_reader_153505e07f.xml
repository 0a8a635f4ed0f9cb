<world>
    <group>
        <transform>
            <scale x="2" y="3" z="4" />
            <rotate angle="90" x="0" y="1" z="0" />
            <translate x="1" y="-2" z="0.5" />
            <rotate angle="-45.5" z="1" />
        </transform>
        <transform>
            <translate y="7" />
        </transform>
    </group>
</world>