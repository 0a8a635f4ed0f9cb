<world>
    <group>
        <transform>
            <translate x="1" y="0" z="0" />
            <rotate angle="90" x="0" y="1" z="0" />
        </transform>
        <group>
            <transform>
                <translate x="0" y="0" z="2" />
                <scale x="2" y="2" z="2" />
            </transform>
        </group>
    </group>
    <group>
        <transform>
            <rotate angle="90" x="0" y="1" z="0" />
            <translate x="1" y="0" z="0" />
        </transform>
    </group>
</world>