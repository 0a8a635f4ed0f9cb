<world>
    <group>
        <transform>
            <translate x="1" />
            <rotate x="0" y="1" z="0" />
        </transform>
    </group>
</world>